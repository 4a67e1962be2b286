#!/usr/bin/env bash
# The one test command (README): installs what a fresh Debian machine lacks,
# then runs formatting, lints, every test (GPU tests on Mesa's software Vulkan,
# window tests under Xvfb, recording checks with the official rerun reader),
# checks the lean core (`--no-default-features`) and runs its tests there,
# and builds the benches. CI runs exactly this (.ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."
# Some sandboxes have a plain file at /dev/null: what one command throws away
# there, the next one reads back, and cargo's rustc probe (`rustc -`, stdin
# from /dev/null) then compiles it (CI once failed in 16 s compiling a Python
# traceback, and cached the failure: see CARGO_TARGET_DIR below). Nothing
# here discards into /dev/null, and it is emptied before each cargo step
# when it is not the device (other programs, pyenv's shims among them, write
# there).
discard="$(mktemp)"
core_tree="$(mktemp)"
empty_dev_null() { [ -c /dev/null ] || : >/dev/null; }

# Each phase's wall time, printed as it ends and again in a summary at the end
# (the CI budget is read from these lines).
timings=()
phase_name=""
phase_start=$SECONDS
phase() {
  if [ -n "$phase_name" ]; then
    timings+=("$(printf '%-28s %5d s' "$phase_name" $((SECONDS - phase_start)))")
    echo "phase: ${timings[-1]}"
  fi
  phase_name="$1"
  phase_start=$SECONDS
}
trap 'phase ""; printf "%s\n" "--- phases" "${timings[@]}" "$(printf "%-28s %5d s" total $SECONDS)"; rm -f "$discard" "$core_tree"' EXIT
phase "system packages"

# System packages: lavapipe (software Vulkan) for wgpu, Xvfb for a real X
# window, the X client libraries winit loads at run time.
packages=(mesa-vulkan-drivers libvulkan1 libegl1 libegl-mesa0 libgl1-mesa-dri
  xvfb xauth libxkbcommon0 libxkbcommon-x11-0 libx11-xcb1 libxcursor1 libxi6 libxrandr2
  python3-venv)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>"$discard" | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

phase "python venv"
# Python tools in a venv: the official rerun reader (same version as the
# crate) and the researchers' baselines (numpy, matplotlib).
venv="${CIRCUMNAV_VENV:-$PWD/.venv}"
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
# The Python package's build backend and tests: maturin, pytest, Dask.
if ! "$venv/bin/python" -c 'import rerun, numpy, matplotlib, maturin, pytest, distributed; assert rerun.__version__ == "0.36.3"' 2>"$discard"; then
  "$venv/bin/pip" install -q --disable-pip-version-check rerun-sdk==0.36.3 numpy matplotlib \
    maturin==1.16.0 'pytest==9.2.*' 'dask[distributed]==2026.8.0'
fi
export CIRCUMNAV_VENV="$venv"

# One profile (release) for tests, the smoke binary and the benches; a target
# directory outside the clone, reused between runs when it exists.
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$HOME/.cache/circumnav-target}"
# cargo caches its rustc probes there, a failed one too (then every later
# build in that directory fails the same way without asking rustc again):
# drop the cache so a probe once poisoned through /dev/null is asked anew.
rm -f "$CARGO_TARGET_DIR/.rustc_info.json"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
chmod 700 "$XDG_RUNTIME_DIR"

phase "fmt"
empty_dev_null
cargo fmt --all -- --check
phase "clippy (default features)"
empty_dev_null
cargo clippy --release --all-targets -- -D warnings
phase "build tests"
empty_dev_null
cargo test --release --no-run
phase "run tests"
empty_dev_null
cargo test --release
# The lean core (no `app`, no `record`): none of the window, GPU or rerun
# crates in its dependency tree, lint-clean, and the core's tests (those
# without `required-features`) passing in it. The dev-dependencies repeat
# the optional ones, so this reuses the dependencies built above.
phase "lean core: tree, clippy"
empty_dev_null
cargo tree -e normal --no-default-features --prefix none >"$core_tree"
if grep -E '^(egui|eframe|wgpu|winit|rerun)' "$core_tree"; then
  echo "error: the build without default features depends on the crates above" >&2
  exit 1
fi
empty_dev_null
cargo clippy --release --no-default-features --all-targets -- -D warnings
# Each feature alone builds and lints clean: `record` needs none of the
# app's crates (its pictures are `picture`'s plain data), `app` none of
# rerun's (lint only: their tests run in the full build above). With
# `--all-targets` the dev-dependencies take part, so every shared crate has
# the default build's features and its checked form is reused.
empty_dev_null
cargo clippy --release --no-default-features --features record --all-targets -- -D warnings
empty_dev_null
cargo clippy --release --no-default-features --features app --all-targets -- -D warnings
phase "lean core: tests"
empty_dev_null
cargo test --release --no-default-features
phase "python package"
# The package (python/: pyo3 over the lean core) built by maturin into the
# venv, as `pip install ./python` builds it, in the same target directory;
# no window, GPU or rerun crate in its tree; lint-clean; its tests against
# the binary built above.
empty_dev_null
cargo tree -p circumnav-python -e normal --prefix none >"$core_tree"
if grep -E '^(egui|eframe|wgpu|winit|rerun)' "$core_tree"; then
  echo "error: the Python package depends on the crates above" >&2
  exit 1
fi
empty_dev_null
PATH="$venv/bin:$PATH" "$venv/bin/pip" install -q --disable-pip-version-check \
  --no-build-isolation --no-deps --force-reinstall ./python
empty_dev_null
cargo clippy --release -p circumnav-python -- -D warnings
empty_dev_null
CIRCUMNAV_BIN="$CARGO_TARGET_DIR/release/circumnav" "$venv/bin/python" -m pytest -q -p no:cacheprovider python/tests
phase "benches (build)"
empty_dev_null
cargo bench --no-run
