//! A formation's recording (issue 19, item 5): `circumnav run
//! formation-6-lossy --rrd` passes `rerun rrd verify`, and rerun's official
//! reader finds per law the radio links as line strips (one row per step,
//! half a strip per directed link, in the palette's news-age colours, fresh
//! and stale both seen over a lossy radio) and each edge's phase error as a
//! scalar series equal to the `--csv` column bit for bit, with a blueprint
//! view of them.

use crate::rerun_common as rc;

use std::collections::{BTreeMap, BTreeSet};
use std::process::Command;

use circumnav::picture::palette::{LINK_DROPPED, LINK_FRESH, LINK_STALE, to_u8};

const READER: &str = r#"
import json, struct, sys
from rerun.experimental import RrdReader

def bits(v):
    return struct.unpack("<Q", struct.pack("<d", v))[0]

links, phase, static = {}, {}, set()
reader = RrdReader(sys.argv[1])
for chunk in reader.stream():
    path = chunk.entity_path
    if chunk.is_static:
        static.add(path)
        continue
    batch = chunk.to_record_batch()
    steps = batch.column("step").to_pylist()
    if path.startswith("/world/links/"):
        strips = batch.column("LineStrips2D:strips").to_pylist()
        colors = batch.column("LineStrips2D:colors").to_pylist()
        rows = links.setdefault(path, [])
        for s, st, c in zip(steps, strips, colors):
            rows.append([s, len(st), [x & 0xFFFFFFFF for x in c]])
    if path.startswith("/plots/phase_error/"):
        values = batch.column("Scalars:scalars").to_pylist()
        phase.setdefault(path, []).extend([s, bits(v[0])] for s, v in zip(steps, values))
for v in list(links.values()) + list(phase.values()):
    v.sort()
json.dump({"links": links, "phase": phase, "static": sorted(static)}, sys.stdout)
"#;

const STEPS: usize = 300;

fn rgba(c: [f32; 4]) -> u64 {
    u64::from(u32::from_be_bytes(to_u8(c)))
}

#[test]
fn links_and_phase_errors_read_back() {
    let dir = rc::Scratch::new("formation-rrd");
    let rrd = dir.path("f.rrd");
    let csv = dir.path("f.csv");
    let out = rc::circumnav(
        &[
            "run",
            "formation-6-lossy",
            "--duration",
            "30",
            "--rrd",
            rrd.to_str().expect("utf-8"),
            "--csv",
            csv.to_str().expect("utf-8"),
        ],
        &[],
    );
    assert!(out.status.success(), "{}", rc::stderr(&out));
    rc::assert_verified(&rrd);

    let script = dir.path("reader.py");
    std::fs::write(&script, READER).expect("write the reader");
    let read = Command::new(rc::venv().join("bin/python"))
        .arg(&script)
        .arg(&rrd)
        .output()
        .expect("run the reader");
    assert!(
        read.status.success(),
        "{}",
        String::from_utf8_lossy(&read.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&read.stdout).expect("reader JSON");

    // The edge errors of the CSV, law by law, at each step (its first row
    // of the law at that step).
    let text = std::fs::read_to_string(&csv).expect("read the CSV");
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name);
    let (law_col, vehicle_col) = (col("law").expect("law"), col("vehicle").expect("vehicle"));
    let edges: Vec<(String, usize)> = header
        .iter()
        .enumerate()
        .filter_map(|(i, h)| {
            let e = h.strip_prefix("e_")?.strip_suffix("_deg")?;
            Some((format!("e_{e}"), i))
        })
        .collect();
    assert_eq!(edges.len(), 6, "a ring of six: {header:?}");
    let mut from_csv: BTreeMap<String, Vec<u64>> = BTreeMap::new();
    for line in lines {
        let f: Vec<&str> = line.split(',').collect();
        if f[vehicle_col] != "0" {
            continue;
        }
        for (name, i) in &edges {
            let e: f64 = f[*i].parse().expect("an edge error");
            from_csv
                .entry(format!("/plots/phase_error/{}/{name}", f[law_col]))
                .or_default()
                .push(e.to_bits());
        }
    }
    assert_eq!(from_csv.len(), 3 * 6, "{:?}", from_csv.keys());

    let statics: BTreeSet<&str> = v["static"]
        .as_array()
        .expect("static")
        .iter()
        .filter_map(|s| s.as_str())
        .collect();
    let phase = v["phase"].as_object().expect("phase");
    for (path, want) in &from_csv {
        let rows = phase
            .get(path)
            .and_then(|r| r.as_array())
            .unwrap_or_else(|| panic!("no {path}; found {:?}", phase.keys()));
        let steps: Vec<i64> = rows.iter().map(|r| r[0].as_i64().expect("step")).collect();
        assert_eq!(steps, (1..=STEPS as i64).collect::<Vec<_>>(), "{path}");
        let got: Vec<u64> = rows.iter().map(|r| r[1].as_u64().expect("bits")).collect();
        assert!(
            got == *want,
            "{path}: the logged e_ij differ from the CSV's"
        );
        assert!(
            statics.contains(path.as_str()),
            "{path} has no series style"
        );
    }

    let palette = [rgba(LINK_FRESH), rgba(LINK_STALE), rgba(LINK_DROPPED)];
    let links = v["links"].as_object().expect("links");
    for law in rc::LAWS {
        let path = format!("/world/links/{law}");
        let rows = links
            .get(&path)
            .and_then(|r| r.as_array())
            .unwrap_or_else(|| panic!("no {path}; found {:?}", links.keys()));
        assert_eq!(rows.len(), STEPS, "{path}: one row per step");
        let mut seen = [false; 3];
        for r in rows {
            assert_eq!(r[1].as_u64(), Some(12), "{path}: each of six hears two");
            for c in r[2].as_array().expect("colours") {
                let c = c.as_u64().expect("a colour");
                let k = palette
                    .iter()
                    .position(|&p| p == c)
                    .unwrap_or_else(|| panic!("{path}: colour {c:#010x} is no news age's"));
                seen[k] = true;
            }
        }
        assert!(
            seen[0] && seen[1],
            "{path}: fresh and stale both seen: {seen:?}"
        );
    }

    let r = rc::read(&rrd);
    let bp = serde_json::to_string(&r.blueprint).expect("json");
    assert!(bp.contains("Phase errors e_ij"), "no phase-error view");
    assert!(
        bp.contains("/plots/phase_error/**"),
        "the view shows no phase errors"
    );
}
