//! The `pullsense` command line: parses flags, reads and writes files, and calls the library.

mod cli;

fn main() {
    std::process::exit(cli::main());
}
