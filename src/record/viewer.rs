//! Finding the viewer: whether `RERUN` turns logging off, whether `rerun`
//! is on the `PATH` (`--spawn`), whether a viewer listens at a URL
//! (`--connect`).

use std::path::Path;
use std::time::Duration;

/// Whether the environment's `RERUN` variable turns logging off (the SDK's
/// own reading of it: `0`, `false`, `off`, any case).
pub fn rerun_env_off() -> bool {
    std::env::var("RERUN").is_ok_and(|v| matches!(v.to_lowercase().as_str(), "0" | "false" | "off"))
}

/// Whether an executable called `name` is on the `PATH`.
pub fn on_path(name: &str) -> bool {
    let Some(path) = std::env::var_os("PATH") else {
        return false;
    };
    std::env::split_paths(&path).any(|dir| is_executable(&dir.join(name)))
}

fn is_executable(p: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt as _;
        p.metadata()
            .is_ok_and(|m| m.is_file() && m.permissions().mode() & 0o111 != 0)
    }
    #[cfg(not(unix))]
    {
        p.is_file()
    }
}

/// Whether something accepts TCP connections at the URL's host and port
/// (`rerun+http://127.0.0.1:9876/proxy`); the error says why not.
pub fn viewer_listening(url: &str) -> Result<(), String> {
    use std::net::{TcpStream, ToSocketAddrs as _};
    let rest = url.split_once("://").map_or(url, |(_, r)| r);
    let authority = rest.split('/').next().unwrap_or(rest);
    let addrs: Vec<_> = authority
        .to_socket_addrs()
        .map_err(|e| format!("cannot resolve {authority}: {e}"))?
        .collect();
    let mut last = format!("{authority} resolves to no address");
    for addr in addrs {
        match TcpStream::connect_timeout(&addr, Duration::from_secs(2)) {
            Ok(_) => return Ok(()),
            Err(e) => last = format!("{addr}: {e}"),
        }
    }
    Err(last)
}
