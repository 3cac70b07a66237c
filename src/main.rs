//! The `pullsense` command line: parses flags, reads and writes files, and calls the library.

mod cli;

fn main() {
    // Die quietly like other command-line tools when the reader of our output goes away
    // (`pullsense … | head`), instead of panicking on a broken pipe.
    #[cfg(unix)]
    // SAFETY: restoring the default disposition of SIGPIPE before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    std::process::exit(cli::main());
}
