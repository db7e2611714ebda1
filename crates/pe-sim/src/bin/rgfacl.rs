//! `rgfacl`: placeholder until the `play` subcommand lands.
fn main() {}
