//! The lesson's questions in the inspector (`Q`): the question's pixel is picked and its
//! ray selected, the answer blanked out of every panel, the student's prediction typed on
//! the command line, then the answer revealed with the step it comes from.

use super::App;
use crate::app::progress::Progress;
use crate::app::tui::command_line::CommandLine;
use crate::app::tui::focus::Tab;
use crate::app::tui::quiz::QuizRun;
use crate::quiz;
use crate::tree::RayTree;

impl App {
    /// `Q`: start the lesson's questions; on a question waiting for its prediction, ask
    /// again; on a revealed one, go on to the next (or finish).
    pub(super) fn quiz_key(&mut self) {
        match &mut self.state.quiz {
            None => self.start_quiz(),
            Some(run) if !run.revealed => self.ask_question(),
            Some(run) => {
                if run.next() {
                    self.ask_question();
                } else {
                    self.finish_quiz();
                }
            }
        }
    }

    fn start_quiz(&mut self) {
        let questions = self
            .state
            .scene
            .lesson
            .as_ref()
            .map(|l| l.questions.clone())
            .unwrap_or_default();
        if questions.is_empty() {
            let why = self.state.scene.no_questions();
            return self.state.say(format!("this scene {why}"));
        }
        // The answers are traced in the scene as saved, each with its question's changes.
        let text = match self.state.source.read() {
            Ok(text) => text,
            Err(e) => return self.state.say(e.to_string()),
        };
        let mut answers = Vec::new();
        for q in &questions {
            let answer = text
                .parse(&q.set)
                .map_err(|e| e.to_string())
                .and_then(|scene| quiz::answer(&scene, q).map_err(|e| e.to_string()));
            match answer {
                Ok(answer) => answers.push(answer),
                Err(why) => return self.state.say(format!("cannot ask: {why}")),
            }
        }
        self.state.quiz = Some(QuizRun::new(questions, answers));
        self.ask_question();
    }

    /// Pick the question's pixel, say the question, open the line for the prediction.
    fn ask_question(&mut self) {
        let Some(run) = &self.state.quiz else { return };
        let (x, y) = run.question().pixel;
        let prompt = run.prompt();
        if self.state.cursor != (x, y) || self.state.recording.is_none() {
            self.pick(x, y);
        } else if let Some(tree) = self.state.recording.as_ref().map(|r| r.tree.clone()) {
            self.select_asked_ray(&tree);
        }
        self.state.say(prompt);
        self.state.command = Some(CommandLine::answering("your prediction> "));
    }

    /// In a tree of the question's pixel, select the ray it asks about.
    pub(super) fn select_asked_ray(&mut self, tree: &RayTree) {
        let Some(run) = &self.state.quiz else { return };
        let q = run.question();
        if (tree.pixel[0], tree.pixel[1]) != q.pixel {
            return;
        }
        if let Ok(node) = quiz::find(tree, q) {
            self.panels.tree.view.reveal(tree, node.id);
        }
    }

    /// The prediction typed: reveal the answer, and show the step it comes from.
    pub(super) fn quiz_answer(&mut self, guess: &str) {
        let Some(run) = &mut self.state.quiz else {
            return;
        };
        // A blank line is no answer: the question is asked again, as it was.
        if guess.trim().is_empty() {
            // Said first: a narrow status line cuts the end.
            let prompt = format!("nothing typed · {}", run.prompt());
            self.state.say(prompt);
            self.state.command = Some(CommandLine::answering("your prediction> "));
            return;
        }
        match run.judge(guess) {
            Ok((said, step)) => {
                self.state.say(said);
                if let Some(step) = step {
                    self.panels.steps.step = step;
                    self.show_tab(Tab::Steps);
                }
            }
            // Asked again, the question said again after what was wrong.
            Err(said) => {
                let prompt = run.prompt();
                self.state.say(format!("{said} · {prompt}"));
                self.state.command = Some(CommandLine::answering("your prediction> "));
            }
        }
    }

    fn finish_quiz(&mut self) {
        let Some(run) = self.state.quiz.take() else {
            return;
        };
        let name = match self.state.scene.lesson.as_ref() {
            Some(lesson) => format!("lesson {}", lesson.number),
            None => self.state.path.display().to_string(),
        };
        let (right, asked) = (run.right, run.len());
        let kept = match Progress::record(&name, asked as u64, right as u64) {
            Ok(tally) => format!(
                "; so far in {name}: {} of {} right",
                tally.right, tally.asked
            ),
            Err(e) => format!(" (progress not kept: {e})"),
        };
        self.state
            .say(format!("quiz done: {right} of {asked} right{kept}"));
    }
}
