//! The `raytree` command line: parses arguments, runs a command, maps errors to exit codes.

use clap::{Parser, Subcommand};
use raytree::app::commands::{
    self, Check, Diagram, Diff, Inspect, LessonCommand, Lessons, Preview, Quiz, Render, Tree,
};
use std::process::ExitCode;

/// Learn and debug Whitted's recursive ray tracing: pick a pixel, read its ray tree.
///
/// With no command, the inspector opens on the first lesson.
#[derive(Parser)]
#[command(name = "raytree", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    Render(Render),
    Tree(Tree),
    Preview(Preview),
    Inspect(Inspect),
    Lessons(Lessons),
    Lesson(LessonCommand),
    Diagram(Diagram),
    Diff(Diff),
    Check(Check),
    Quiz(Quiz),
}

fn main() -> ExitCode {
    let result = match Cli::parse().command {
        None => commands::default_job(),
        Some(Command::Render(c)) => c.run(),
        Some(Command::Tree(c)) => c.run(),
        Some(Command::Preview(c)) => c.run(),
        Some(Command::Inspect(c)) => c.run(),
        Some(Command::Lessons(c)) => c.run(),
        Some(Command::Lesson(c)) => c.run(),
        Some(Command::Diagram(c)) => c.run(),
        Some(Command::Diff(c)) => c.run(),
        Some(Command::Check(c)) => c.run(),
        Some(Command::Quiz(c)) => c.run(),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error}");
            ExitCode::from(error.exit_code())
        }
    }
}
