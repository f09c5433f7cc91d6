//! `wmr-nav config`: prints the default configuration as TOML, every table and key under a
//! comment from its documentation, or with `--schema` the JSON Schema of a config file. Both come
//! from the library's [`Config`], whose field docs are read into the schema at compile time.

use crate::common::GlobalArgs;
use std::process::ExitCode;
use wmr_nav::config::Config;

/// Arguments of `wmr-nav config`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Print the JSON Schema of a config file (draft 2020-12, with descriptions and defaults)
    /// instead, for editors to check and complete config files.
    #[arg(long)]
    pub schema: bool,
}

/// Runs the command.
pub fn run(_g: &GlobalArgs, a: Args) -> anyhow::Result<ExitCode> {
    if a.schema {
        outln!("{}", serde_json::to_string_pretty(&Config::schema())?);
    } else {
        out!("{}", Config::annotated_defaults());
    }
    Ok(ExitCode::SUCCESS)
}
