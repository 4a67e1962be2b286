//! The `circumnav` binary: the process-wide set-up the library must not do
//! (the Ctrl-C handler, the environment), then [`circumnav::cli`] does the
//! rest: arguments, the command, exit codes.

use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use clap::Parser as _;

use circumnav::cli::{Cli, exit_code};

fn main() -> ExitCode {
    let cli = Cli::parse();
    #[cfg(feature = "app")]
    if cli.is_headless() {
        quiet_display_probes();
    }
    let interrupt = Arc::new(AtomicBool::new(false));
    if cli.is_interruptible() {
        // Before any work, so that whatever is announced can be interrupted.
        let flag = Arc::clone(&interrupt);
        if let Err(e) = ctrlc::set_handler(move || flag.store(true, Ordering::SeqCst)) {
            eprintln!("warning: cannot catch Ctrl-C ({e}); it will end the run without a report");
        }
    }
    exit_code(cli.run(interrupt))
}

/// Keeps a headless command's Vulkan instance from probing the window
/// systems. wgpu enables the Wayland and X11 surface extensions on every
/// Vulkan instance, and Mesa's device-select layer (an implicit layer every
/// Mesa Vulkan install carries) answers them by connecting to the Wayland
/// compositor and the X server to find the display's GPU: libwayland then
/// prints `XDG_RUNTIME_DIR is invalid or not set` on stderr wherever there
/// is no login session (ssh, containers, CI), and a set `DISPLAY` costs a
/// round trip to the X server. Without a display there is nothing to
/// match, so the layer is turned off with its own switch, unless the user
/// set it.
#[cfg(feature = "app")]
fn quiet_display_probes() {
    const SWITCH: &str = "NODEVICE_SELECT";
    if std::env::var_os(SWITCH).is_none() {
        // SAFETY: no other thread exists yet (nothing has started one
        // before this call in `main`), so nothing reads the environment
        // while it changes.
        unsafe { std::env::set_var(SWITCH, "1") };
    }
}
