//! `raytree preview`: the scene in half blocks, as wide as the terminal.

use super::{CommandError, SceneArgs, SettingsArgs, SizeArgs, print};
use crate::app::preview::{ColorMode, fit, to_ansi, trace_small};
use crate::scene::MAX_SIDE;
use std::io::IsTerminal;

/// Print a low-resolution colour preview of the scene.
#[derive(clap::Args, Debug)]
pub struct Preview {
    #[command(flatten)]
    scene: SceneArgs,
    /// Width of the preview in terminal columns (default: the terminal's width).
    #[arg(long)]
    cols: Option<u32>,
    #[command(flatten)]
    size: SizeArgs,
    #[command(flatten)]
    settings: SettingsArgs,
}

impl Preview {
    /// Run the command.
    pub fn run(self) -> Result<(), CommandError> {
        let scene = self
            .size
            .load(&self.scene.source(), self.settings.settings())?;
        let cols = self
            .cols
            .unwrap_or_else(terminal_columns)
            .clamp(1, MAX_SIDE);
        let (w, h) = fit(&scene, cols, u32::MAX / 4);
        print(&to_ansi(&trace_small(&scene, w, h), ColorMode::from_env()))
    }
}

fn terminal_columns() -> u32 {
    if std::io::stdout().is_terminal()
        && let Ok((cols, _)) = crossterm::terminal::size()
    {
        return u32::from(cols);
    }
    80
}
