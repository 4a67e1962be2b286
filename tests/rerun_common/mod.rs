//! Shared by the `rerun_*` tests: run the real binary, then check its
//! recording with the official tools (`rerun rrd verify`, and
//! `rerun.experimental.RrdReader` from the same `rerun-sdk==0.36.3`).
//!
//! The tools live in a Python venv: `CIRCUMNAV_VENV`, or `<repo>/.venv`
//! (`scripts/test.sh` creates it). A missing venv fails the tests, with a
//! message saying how to make one; it never skips them.
#![allow(dead_code)]

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;

/// The seed-pulse run: 300 s at dt 0.1.
pub const SEED_PULSE_STEPS: u64 = 3000;
/// The laws seed-pulse flies.
pub const LAWS: [&str; 3] = ["gvf-sum", "gvf-normalized", "lyapunov"];

/// The entities logged once per simulation step (k = 1..N).
pub fn per_step_entities(laws: &[&str]) -> Vec<String> {
    let mut v = vec!["/world/target".to_owned(), "/world/path".to_owned()];
    for law in laws {
        v.push(format!("/world/vehicles/{law}"));
        v.push(format!("/world/vehicles/{law}/heading"));
        v.push(format!("/plots/radial_error/{law}"));
        v.push(format!("/plots/turn_rate/{law}"));
        v.push(format!("/plots/heading_error/{law}"));
    }
    v
}

/// The binary under test.
pub fn bin() -> &'static str {
    env!("CARGO_BIN_EXE_circumnav")
}

/// The venv holding the official rerun tools.
pub fn venv() -> PathBuf {
    let dir = std::env::var_os("CIRCUMNAV_VENV")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join(".venv"));
    let python = dir.join("bin/python");
    let rerun = dir.join("bin/rerun");
    assert!(
        python.exists() && rerun.exists(),
        "the recording tests need the official rerun tools in a Python venv at {} \
         (set CIRCUMNAV_VENV to use another). Create it with:\n  \
         python3 -m venv {0} && {0}/bin/pip install rerun-sdk==0.36.3 numpy matplotlib\n\
         (scripts/test.sh does this)",
        dir.display()
    );
    dir
}

/// A scratch folder, removed on drop.
pub struct Scratch(pub PathBuf);

impl Scratch {
    pub fn new(test: &str) -> Self {
        let dir = std::env::temp_dir().join(format!("circumnav-{test}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("create scratch dir");
        Self(dir)
    }

    pub fn path(&self, name: &str) -> PathBuf {
        self.0.join(name)
    }

    /// The names of the files in the folder, sorted.
    pub fn files(&self) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(&self.0)
            .expect("read scratch dir")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// Runs the binary with `args`, `RERUN` unset unless `env` sets it.
pub fn circumnav(args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut cmd = Command::new(bin());
    cmd.args(args).env_remove("RERUN");
    for (k, v) in env {
        cmd.env(k, v);
    }
    cmd.output().expect("run circumnav")
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// `rerun rrd verify FILE` must exit 0.
#[track_caller]
pub fn assert_verified(rrd: &Path) {
    let out = Command::new(venv().join("bin/rerun"))
        .args(["rrd", "verify"])
        .arg(rrd)
        .output()
        .expect("run rerun rrd verify");
    assert!(
        out.status.success(),
        "rerun rrd verify {} failed ({}):\n{}{}",
        rrd.display(),
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// What the official reader finds in a recording.
pub struct Recording {
    /// Temporal entities: path → (rows, step of each row, timelines).
    pub temporal: BTreeMap<String, (u64, Vec<i64>, Vec<String>)>,
    /// Entities with static data.
    pub static_entities: Vec<String>,
    /// Text events: (step, level, text), by step.
    pub events: Vec<(i64, String, String)>,
    /// Radial error per law: (step, f64 bits), by step.
    pub radial_error_bits: BTreeMap<String, Vec<(i64, u64)>>,
    /// The blueprint: entity path → its components (as JSON).
    pub blueprint: Vec<(String, Value)>,
}

impl Recording {
    /// The rows of a temporal entity (panics, listing what exists, if absent).
    #[track_caller]
    pub fn rows(&self, path: &str) -> &(u64, Vec<i64>, Vec<String>) {
        self.temporal.get(path).unwrap_or_else(|| {
            panic!(
                "no temporal entity {path}; found {:?}",
                self.temporal.keys().collect::<Vec<_>>()
            )
        })
    }

    /// Asserts the entity has exactly one row per step k = 1..=n, on both
    /// timelines.
    #[track_caller]
    pub fn assert_one_row_per_step(&self, path: &str, n: u64) {
        let (rows, steps, timelines) = self.rows(path);
        assert_eq!(*rows, n, "{path}: {rows} rows for {n} steps");
        let mut s = steps.clone();
        s.sort_unstable();
        let expected: Vec<i64> = (1..=n as i64).collect();
        assert!(s == expected, "{path}: the rows are not the steps 1..={n}");
        assert_eq!(
            timelines,
            &vec!["sim_time".to_owned(), "step".to_owned()],
            "{path}: timelines"
        );
    }

    /// The events whose text contains `needle`.
    pub fn events_with(&self, needle: &str) -> Vec<&(i64, String, String)> {
        self.events
            .iter()
            .filter(|e| e.2.contains(needle))
            .collect()
    }
}

const READER: &str = r#"
import json, struct, sys
from rerun.experimental import RrdReader

def bits(v):
    return struct.unpack("<Q", struct.pack("<d", v))[0]

reader = RrdReader(sys.argv[1])
temporal, static, events, radial = {}, set(), [], {}
for chunk in reader.stream():
    path = chunk.entity_path
    if path.startswith("/__"):
        continue
    if chunk.is_static:
        static.add(path)
        continue
    batch = chunk.to_record_batch()
    names = batch.column_names
    steps = batch.column("step").to_pylist() if "step" in names else [None] * chunk.num_rows
    e = temporal.setdefault(path, {"rows": 0, "steps": [], "timelines": set()})
    e["rows"] += chunk.num_rows
    e["steps"].extend(steps)
    e["timelines"].update(chunk.timeline_names)
    if path == "/events":
        texts = batch.column("TextLog:text").to_pylist()
        levels = batch.column("TextLog:level").to_pylist()
        for s, t, l in zip(steps, texts, levels):
            events.append([s, l[0] if l else "", t[0]])
    if path.startswith("/plots/radial_error/"):
        law = path.rsplit("/", 1)[1]
        values = batch.column("Scalars:scalars").to_pylist()
        radial.setdefault(law, []).extend([s, bits(v[0])] for s, v in zip(steps, values))
for e in temporal.values():
    e["timelines"] = sorted(e["timelines"])
blueprint = []
for store in reader.blueprints():
    for chunk in reader.stream(store=store):
        batch = chunk.to_record_batch()
        cols = {}
        for name in batch.column_names:
            if ":" in name:
                cols[name] = json.loads(json.dumps(batch.column(name).to_pylist(), default=str))
        blueprint.append([chunk.entity_path, cols])
events.sort(key=lambda e: e[0])
for v in radial.values():
    v.sort()
json.dump({"temporal": temporal, "static": sorted(static), "events": events,
           "radial": radial, "blueprint": blueprint}, sys.stdout)
"#;

/// Reads a recording back with `rerun.experimental.RrdReader`.
pub fn read(rrd: &Path) -> Recording {
    let script = rrd.with_extension("reader.py");
    std::fs::write(&script, READER).expect("write the reader script");
    let out = Command::new(venv().join("bin/python"))
        .arg(&script)
        .arg(rrd)
        .output()
        .expect("run the rerun reader");
    let _ = std::fs::remove_file(&script);
    assert!(
        out.status.success(),
        "reading {} with RrdReader failed:\n{}",
        rrd.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).expect("reader JSON");
    let temporal = v["temporal"]
        .as_object()
        .expect("temporal")
        .iter()
        .map(|(p, e)| {
            let steps = e["steps"]
                .as_array()
                .expect("steps")
                .iter()
                .map(|s| s.as_i64().expect("step"))
                .collect();
            let timelines = e["timelines"]
                .as_array()
                .expect("timelines")
                .iter()
                .map(|t| t.as_str().expect("timeline").to_owned())
                .collect();
            (
                p.clone(),
                (e["rows"].as_u64().expect("rows"), steps, timelines),
            )
        })
        .collect();
    let static_entities = v["static"]
        .as_array()
        .expect("static")
        .iter()
        .map(|s| s.as_str().expect("path").to_owned())
        .collect();
    let events = v["events"]
        .as_array()
        .expect("events")
        .iter()
        .map(|e| {
            (
                e[0].as_i64().expect("event step"),
                e[1].as_str().unwrap_or_default().to_owned(),
                e[2].as_str().expect("event text").to_owned(),
            )
        })
        .collect();
    let radial_error_bits = v["radial"]
        .as_object()
        .expect("radial")
        .iter()
        .map(|(law, rows)| {
            let rows = rows
                .as_array()
                .expect("rows")
                .iter()
                .map(|r| (r[0].as_i64().expect("step"), r[1].as_u64().expect("bits")))
                .collect();
            (law.clone(), rows)
        })
        .collect();
    let blueprint = v["blueprint"]
        .as_array()
        .expect("blueprint")
        .iter()
        .map(|b| (b[0].as_str().expect("path").to_owned(), b[1].clone()))
        .collect();
    Recording {
        temporal,
        static_entities,
        events,
        radial_error_bits,
        blueprint,
    }
}

const COLOURS: &str = r#"
import json, sys
from rerun.experimental import RrdReader

out = {}
for chunk in RrdReader(sys.argv[1]).stream():
    if not chunk.is_static or chunk.entity_path.startswith("/__"):
        continue
    batch = chunk.to_record_batch()
    for name in batch.column_names:
        if name.endswith(":colors"):
            colours = [c for row in batch.column(name).to_pylist() if row for c in row]
            out.setdefault(chunk.entity_path, {}).setdefault(name, []).extend(colours)
json.dump(out, sys.stdout)
"#;

/// The static colours of a recording, read back with
/// `rerun.experimental.RrdReader`: entity path → component column (e.g.
/// `Points2D:colors`) → every colour logged there, as 8-bit sRGB RGBA.
pub fn static_colours(rrd: &Path) -> BTreeMap<String, BTreeMap<String, Vec<[u8; 4]>>> {
    let script = rrd.with_extension("colours.py");
    std::fs::write(&script, COLOURS).expect("write the colour reader script");
    let out = Command::new(venv().join("bin/python"))
        .arg(&script)
        .arg(rrd)
        .output()
        .expect("run the rerun reader");
    let _ = std::fs::remove_file(&script);
    assert!(
        out.status.success(),
        "reading the colours of {} with RrdReader failed:\n{}",
        rrd.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    let v: BTreeMap<String, BTreeMap<String, Vec<u32>>> =
        serde_json::from_slice(&out.stdout).expect("reader JSON");
    // rerun packs a colour as 0xRRGGBBAA.
    v.into_iter()
        .map(|(path, cols)| {
            let cols = cols
                .into_iter()
                .map(|(c, list)| (c, list.into_iter().map(u32::to_be_bytes).collect()))
                .collect();
            (path, cols)
        })
        .collect()
}

const ARROWS: &str = r#"
import json, sys
from rerun.experimental import RrdReader

rows = []
for chunk in RrdReader(sys.argv[1]).stream():
    if chunk.is_static or chunk.entity_path != sys.argv[2]:
        continue
    batch = chunk.to_record_batch()
    steps = batch.column("step").to_pylist()
    origins = batch.column("Arrows2D:origins").to_pylist()
    vectors = batch.column("Arrows2D:vectors").to_pylist()
    rows.extend([s, o, v] for s, o, v in zip(steps, origins, vectors))
rows.sort(key=lambda r: r[0])
json.dump(rows, sys.stdout)
"#;

/// One row of logged arrows: the step, then each arrow's origin and vector.
pub type ArrowRow = (i64, Vec<[f32; 2]>, Vec<[f32; 2]>);

/// The temporal `Arrows2D` rows of `entity` (e.g. `/world/field`), by step,
/// read back with `rerun.experimental.RrdReader`.
pub fn arrows(rrd: &Path, entity: &str) -> Vec<ArrowRow> {
    let script = rrd.with_extension("arrows.py");
    std::fs::write(&script, ARROWS).expect("write the arrow reader script");
    let out = Command::new(venv().join("bin/python"))
        .arg(&script)
        .arg(rrd)
        .arg(entity)
        .output()
        .expect("run the rerun reader");
    let _ = std::fs::remove_file(&script);
    assert!(
        out.status.success(),
        "reading the arrows of {} with RrdReader failed:\n{}",
        rrd.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("reader JSON")
}
