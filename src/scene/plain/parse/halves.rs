//! A large array read in two halves, the second on a thread of its own: of a generated
//! scene's 100,000 spheres, which are most of its text, reading is most of the load.
//!
//! Only an array of inline tables a line each is tried (its first item a `{` on a line
//! of its own), a few times a document at most. The second half starts at a line that
//! opens an inline table, past the middle of the text: a guess at an item's start,
//! which the first half's reading checks. Only when that reading, item by item, comes
//! to that very byte between two items of the array is the second half's reading taken;
//! it read from there what this thread would have. Otherwise (the guess lay in a later
//! array, or in one inside this one) this thread has read the whole array itself, and
//! calls the other off, which stops at its next item.

use super::{Node, Reader};
use crate::scene::limits::MAX_TABLES;
use std::sync::atomic::{AtomicBool, Ordering};

/// A top-level array with less text than this after its start is read on one thread.
pub(super) const HALVES_FROM: usize = 1 << 20;

/// The arrays of a document tried in halves at most: a guess that comes to nothing
/// costs a thread started and an item read.
pub(super) const TRIES: u8 = 8;

/// How far past the middle a line that opens an inline table is looked for.
const LOOK_FOR: usize = 4096;

impl<'t> Reader<'t> {
    /// Where the second half of the array begun here may be read from, for an array of
    /// inline tables a line each: the first line past the middle of the text after here
    /// that opens an inline table (one-line tables, in the plain subset: no string or
    /// comment holds a line's start). None for another array, for a text too short to
    /// gain by it, or once the document's tries are spent.
    pub(super) fn split_point(&self) -> Option<usize> {
        let rest = self.bytes.len() - self.at;
        if rest < self.halves_from || self.tries == 0 {
            return None;
        }
        let blank = self.bytes[self.at..]
            .iter()
            .position(|b| !matches!(b, b' ' | b'\t' | b'\r' | b'\n'))?;
        let before_first = &self.bytes[self.at..self.at + blank];
        if self.bytes[self.at + blank] != b'{' || !before_first.contains(&b'\n') {
            return None;
        }
        let middle = self.at + rest / 2;
        let near = &self.bytes[middle..(middle + LOOK_FOR).min(self.bytes.len())];
        memchr::memchr_iter(b'\n', near).find_map(|end| {
            let line = &near[end + 1..];
            let indent = line.iter().position(|b| !matches!(b, b' ' | b'\t'))?;
            (line[indent] == b'{').then_some(middle + end + 1 + indent)
        })
    }

    /// The array's items from here, those from `split` on read on a thread of its own.
    pub(super) fn items_in_halves(&mut self, split: usize) -> Option<Vec<Node<'t>>> {
        self.tries -= 1;
        let mut second = Reader {
            at: split,
            tables: 0,
            tries: 0,
            ..*self
        };
        let called_off = AtomicBool::new(false);
        let (first, rest) = std::thread::scope(|scope| {
            let read = || {
                let items = second
                    .items(None, Some(&called_off))
                    .map(|(items, _)| items);
                (items, second.at, second.tables)
            };
            // Without a thread to be had, the one there is reads all of it.
            let Ok(rest) = std::thread::Builder::new().spawn_scoped(scope, read) else {
                return (self.items(None, None), None);
            };
            let first = self.items(Some(split), None);
            if !first.as_ref().is_some_and(|&(_, stopped)| stopped) {
                called_off.store(true, Ordering::Relaxed);
            }
            (first, Some(rest.join()))
        });
        let (mut items, stopped) = first?;
        let Some(rest) = rest.filter(|_| stopped) else {
            // `split` was no item's start of this array: this thread read all of it.
            return Some(items);
        };
        let (rest, at, tables) = rest.unwrap_or_else(|panic| std::panic::resume_unwind(panic));
        items.extend(rest?);
        self.at = at;
        self.tables += tables;
        (self.tables <= MAX_TABLES).then_some(items)
    }
}

#[cfg(test)]
mod tests {
    use super::super::{Value, document_halved_from, span};
    use super::*;

    /// `items` inline tables of a key's array, a line each, and a table after it.
    fn generated(items: usize) -> String {
        let mut text = String::from("spheres = [\n");
        for i in 0..items {
            text += &format!(
                "{{center=[{i}.5,0.2,-{i}],radius=0.2,material=\"m{}\"}},\n",
                i % 3
            );
        }
        text + "]\n[camera]\neye = [0, 9, 16]\n"
    }

    fn in_halves(text: &str) -> Option<Vec<(&str, Node<'_>)>> {
        document_halved_from(text, 1024)
    }

    fn on_one_thread(text: &str) -> Option<Vec<(&str, Node<'_>)>> {
        document_halved_from(text, usize::MAX)
    }

    #[test]
    fn an_array_read_in_halves_is_the_array_read_on_one_thread() {
        let text = generated(500);
        // The second half starts at an item of the array, which the first comes to.
        let mut reader = Reader {
            text: &text,
            bytes: text.as_bytes(),
            at: "spheres = [".len(),
            depth: 1,
            tables: 0,
            halves_from: 1024,
            tries: TRIES,
        };
        let split = reader.split_point().expect("a split");
        assert!(split > text.len() / 2 && text[split..].starts_with("{center="));
        assert!(
            reader
                .items(Some(split), None)
                .is_some_and(|(_, stopped)| stopped)
        );
        let halves = in_halves(&text).expect("plain");
        assert_eq!(Some(&halves), on_one_thread(&text).as_ref());
        let Value::Array { items, .. } = &halves[0].1.value else {
            panic!("an array");
        };
        assert_eq!(items.len(), 500);
        assert_eq!(
            items[499].span,
            span(text.rfind("{center=[499").unwrap()..text.rfind("},").unwrap() + 1)
        );
    }

    /// The split point of the array that opens at `at` (its `[`) in `text`.
    fn split_of(text: &str, at: usize) -> Option<usize> {
        let reader = Reader {
            text,
            bytes: text.as_bytes(),
            at: at + 1,
            depth: 1,
            tables: 0,
            halves_from: 1024,
            tries: TRIES,
        };
        reader.split_point()
    }

    #[test]
    fn a_guess_that_is_no_item_of_the_array_is_read_past() {
        // The guess lies in an array inside this one, whose lines open inline tables.
        let mut nested = String::from("x = [\n{a = 0},\n[\n");
        for i in 0..200 {
            nested += &format!("{{a = {i}, b = \"{}\"}},\n", "-".repeat(20));
        }
        nested += "],\r\n1.5]\n";
        let split = split_of(&nested, nested.find('[').unwrap()).expect("a guess");
        assert!(split > nested.find("[\n{a = 0").unwrap());
        // Or in a later array, which is then tried itself.
        let later = format!(
            "lights = [\n  {{a = 1}}, # one light\n]\n{}",
            generated(500)
        );
        let split = split_of(&later, later.find('[').unwrap()).expect("a guess");
        assert!(split > later.find("spheres").unwrap());
        for text in [&nested, &later] {
            assert!(in_halves(text).is_some());
            assert_eq!(in_halves(text), on_one_thread(text));
        }
        // An array whose first item is no inline table on a line of its own, as a
        // `[[spheres]]` table's `center` is, is not tried.
        let numbers = format!("center = [1, 2, 3]\n{}", generated(500));
        assert_eq!(split_of(&numbers, numbers.find('[').unwrap()), None);
        let inline = format!(
            "x = [{{a = 1}},\n{}",
            &generated(500)["spheres = [\n".len()..]
        );
        assert_eq!(split_of(&inline, inline.find('[').unwrap()), None);
    }

    #[test]
    fn a_fault_or_a_table_too_many_in_the_second_half_is_a_fault_of_the_whole() {
        let text = generated(500);
        let at = text.rfind("radius=0.2").unwrap();
        let broken = format!(
            "{}radius=0..2{}",
            &text[..at],
            &text[at + "radius=0.2".len()..]
        );
        assert_eq!(in_halves(&broken), None);
        assert_eq!(on_one_thread(&broken), None);
        // Both halves' tables count to the limit: 500 more than there is room for by one
        // is a fault, 500 into room for 500 is not.
        for (room, plain) in [(499, false), (500, true)] {
            let mut reader = Reader {
                text: &text,
                bytes: text.as_bytes(),
                at: "spheres = [".len(),
                depth: 1,
                tables: MAX_TABLES - room,
                halves_from: 1024,
                tries: TRIES,
            };
            let split = reader.split_point().expect("a split");
            assert_eq!(reader.items_in_halves(split).is_some(), plain, "{room}");
        }
    }
}
