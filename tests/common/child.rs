//! A child process whose output is read as it comes, so a test can wait
//! for a line it prints (an event) instead of sleeping for a guessed time.

use std::io::{Read, Write};
use std::process::{Child, ChildStdin, Command, ExitStatus, Stdio};
use std::sync::{Arc, Condvar, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

/// What has been read from one pipe so far, with a signal on each read.
#[derive(Default)]
struct Stream {
    bytes: Mutex<Vec<u8>>,
    grew: Condvar,
}

fn drain(mut pipe: impl Read + Send + 'static, into: Arc<Stream>) -> JoinHandle<()> {
    std::thread::spawn(move || {
        let mut buf = [0u8; 8192];
        loop {
            match pipe.read(&mut buf) {
                Ok(0) | Err(_) => break,
                Ok(n) => {
                    let mut b = into.bytes.lock().unwrap_or_else(|e| e.into_inner());
                    b.extend_from_slice(&buf[..n]);
                    into.grew.notify_all();
                }
            }
        }
        // End of the stream: wake anyone still waiting.
        into.grew.notify_all();
    })
}

/// A running child with stdout and stderr read in the background.
pub struct Watched {
    child: Child,
    stdin: Option<ChildStdin>,
    stdout: Arc<Stream>,
    stderr: Arc<Stream>,
    readers: Vec<JoinHandle<()>>,
}

/// How a watched child ended.
pub struct Ended {
    pub status: ExitStatus,
    pub stdout: String,
    pub stderr: String,
}

impl Watched {
    /// Starts `cmd` with both outputs piped (and stdin closed).
    pub fn spawn(cmd: &mut Command) -> Self {
        Self::start(cmd.stdin(Stdio::null()))
    }

    /// Runs the shell command line `line` in a pseudo-terminal (util-linux
    /// `script`): what it writes to the terminal comes out on stdout, and
    /// [`Watched::type_ctrl_c`] types Ctrl-C into the terminal. `CI` is
    /// removed from the environment, then `env` is set.
    pub fn spawn_terminal(line: &str, env: &[(&str, &str)]) -> Self {
        let mut cmd = Command::new("script");
        // -q quiet, -e the command's exit code, -f flush as it comes.
        cmd.args(["-qefc", line, "/dev/null"])
            .env_remove("CI")
            .stdin(Stdio::piped());
        for (k, v) in env {
            cmd.env(k, v);
        }
        Self::start(&mut cmd)
    }

    fn start(cmd: &mut Command) -> Self {
        let mut child = cmd
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect(
                "start the child (the terminal tests need util-linux `script`; \
                 Debian: bsdutils)",
            );
        let stdout = Arc::new(Stream::default());
        let stderr = Arc::new(Stream::default());
        let readers = vec![
            drain(child.stdout.take().expect("stdout"), Arc::clone(&stdout)),
            drain(child.stderr.take().expect("stderr"), Arc::clone(&stderr)),
        ];
        Self {
            stdin: child.stdin.take(),
            child,
            stdout,
            stderr,
            readers,
        }
    }

    /// The child's process id.
    pub fn id(&self) -> u32 {
        self.child.id()
    }

    /// Waits until stderr contains `needle` (true), or the child has exited
    /// or `limit` has passed without it (false). Wakes on every read, so it
    /// returns as soon as the text is there.
    pub fn wait_for_stderr(&mut self, needle: &str, limit: Duration) -> bool {
        let stream = Arc::clone(&self.stderr);
        self.wait_for(&stream, needle, limit)
    }

    /// [`Watched::wait_for_stderr`] on stdout (a terminal's transcript).
    pub fn wait_for_stdout(&mut self, needle: &str, limit: Duration) -> bool {
        let stream = Arc::clone(&self.stdout);
        self.wait_for(&stream, needle, limit)
    }

    fn wait_for(&mut self, stream: &Stream, needle: &str, limit: Duration) -> bool {
        let deadline = Instant::now() + limit;
        let mut bytes = stream.bytes.lock().unwrap_or_else(|e| e.into_inner());
        loop {
            if String::from_utf8_lossy(&bytes).contains(needle) {
                return true;
            }
            let now = Instant::now();
            if now >= deadline {
                return false;
            }
            // The timeout only bounds a check for an exited child.
            let wait = (deadline - now).min(Duration::from_millis(200));
            bytes = stream
                .grew
                .wait_timeout(bytes, wait)
                .unwrap_or_else(|e| e.into_inner())
                .0;
            if self.child.try_wait().ok().flatten().is_some() {
                return String::from_utf8_lossy(&bytes).contains(needle);
            }
        }
    }

    /// Types Ctrl-C into the terminal of [`Watched::spawn_terminal`]: the
    /// terminal sends SIGINT to the program in the foreground.
    pub fn type_ctrl_c(&mut self) {
        let stdin = self.stdin.as_mut().expect("a terminal child");
        stdin.write_all(&[0x03]).expect("type Ctrl-C");
        stdin.flush().expect("flush");
    }

    /// Sends SIGINT, as Ctrl-C in a terminal does.
    pub fn interrupt(&self) {
        let status = Command::new("kill")
            .args(["-INT", &self.id().to_string()])
            .status()
            .expect("run kill");
        assert!(status.success(), "kill -INT {}", self.id());
    }

    /// What stdout holds so far.
    pub fn stdout_so_far(&self) -> String {
        let b = self.stdout.bytes.lock().unwrap_or_else(|e| e.into_inner());
        String::from_utf8_lossy(&b).into_owned()
    }

    /// What stderr holds so far.
    pub fn stderr_so_far(&self) -> String {
        let b = self.stderr.bytes.lock().unwrap_or_else(|e| e.into_inner());
        String::from_utf8_lossy(&b).into_owned()
    }

    /// Waits for the child to exit (killing it after `limit`, which fails
    /// the test) and returns its status and everything it printed.
    pub fn finish(mut self, limit: Duration) -> Ended {
        let deadline = Instant::now() + limit;
        let status = loop {
            if let Some(s) = self.child.try_wait().expect("poll the child") {
                break s;
            }
            if Instant::now() > deadline {
                let _ = self.child.kill();
                let _ = self.child.wait();
                panic!(
                    "the child did not exit within {limit:?}; stderr:\n{}",
                    self.stderr_so_far()
                );
            }
            std::thread::sleep(Duration::from_millis(20));
        };
        for r in self.readers.drain(..) {
            let _ = r.join();
        }
        let text = |s: &Stream| {
            let b = s.bytes.lock().unwrap_or_else(|e| e.into_inner());
            String::from_utf8_lossy(&b).into_owned()
        };
        Ended {
            status,
            stdout: text(&self.stdout),
            stderr: text(&self.stderr),
        }
    }
}

impl Drop for Watched {
    fn drop(&mut self) {
        // A test that panicked mid-way leaves no process behind.
        if self.child.try_wait().ok().flatten().is_none() {
            let _ = self.child.kill();
            let _ = self.child.wait();
        }
    }
}

/// Text that only the progress bar draws (`… 42%  t = 126.0 s …`).
pub const BAR: &str = "%  t = ";

/// Longer than the bar's one-second wait: a run interrupted after this
/// would have drawn the bar, had it been allowed to.
pub const PAST_THE_BAR: Duration = Duration::from_millis(1500);

/// `'…'` for a shell command line.
pub fn quote(s: &str) -> String {
    format!("'{}'", s.replace('\'', r"'\''"))
}

/// Runs the shell command line `line` (a long run) in a pseudo-terminal,
/// with `env`, until `flying` shows, then until the bar shows (or, with
/// `expect_bar` false, until [`PAST_THE_BAR`] has passed), then types
/// Ctrl-C. Returns how it ended; its stdout is the terminal's transcript.
pub fn terminal_run(line: &str, env: &[(&str, &str)], flying: &str, expect_bar: bool) -> Ended {
    let mut child = Watched::spawn_terminal(line, env);
    assert!(
        child.wait_for_stdout(flying, Duration::from_secs(120)),
        "no `{flying}` on the terminal: {:?}",
        child.stdout_so_far()
    );
    if expect_bar {
        assert!(
            child.wait_for_stdout(BAR, Duration::from_secs(120)),
            "no progress bar on the terminal: {:?}",
            child.stdout_so_far()
        );
    } else {
        // The outcome cannot depend on this wait: a bar must never come.
        std::thread::sleep(PAST_THE_BAR);
    }
    child.type_ctrl_c();
    child.finish(Duration::from_secs(120))
}

/// Runs `cmd` (a long run) on pipes until `flying` shows on stderr and
/// [`PAST_THE_BAR`] has passed, then sends SIGINT. Returns how it ended.
pub fn piped_run(cmd: &mut Command, flying: &str) -> Ended {
    let mut child = Watched::spawn(cmd);
    assert!(
        child.wait_for_stderr(flying, Duration::from_secs(120)),
        "no `{flying}` on stderr: {}",
        child.stderr_so_far()
    );
    // The outcome cannot depend on this wait: a bar must never come.
    std::thread::sleep(PAST_THE_BAR);
    child.interrupt();
    child.finish(Duration::from_secs(120))
}
