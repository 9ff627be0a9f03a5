//! The `versor` command line.

use clap::Parser;

/// See one rotation in every representation, and convert streams of them.
#[derive(Parser, Debug)]
#[command(name = "versor", version, about)]
struct Cli {}

fn main() {
    let _cli = Cli::parse();
}
