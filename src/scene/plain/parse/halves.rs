//! A large array read in two halves, the second on a thread of its own: of a generated
//! scene's 100,000 spheres, which are most of its text, reading is most of the load.
//!
//! The second half starts at a line that opens an inline table, past the middle of the
//! text: a guess at an item's start, which the first half's reading checks. Only when
//! that reading, item by item, comes to that very byte between two items of the array
//! is the second half's reading taken; it read from there what this thread would have.
//! Otherwise this thread has read the whole array itself, as it would have anyway.

use super::{Node, Reader};
use crate::scene::limits::MAX_TABLES;

/// A top-level array with less text than this after its start is read on one thread.
pub(super) const HALVES_FROM: usize = 1 << 20;

/// How far past the middle a line that opens an inline table is looked for.
const LOOK_FOR: usize = 4096;

impl<'t> Reader<'t> {
    /// Where the second half of the array begun here may be read from: the first line
    /// past the middle of the text after here that opens an inline table (one-line
    /// tables, in the plain subset: no string or comment holds a line's start). None for
    /// a text too short to gain by it.
    pub(super) fn split_point(&self) -> Option<usize> {
        let rest = self.bytes.len() - self.at;
        if rest < self.halves_from {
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
        let mut second = Reader {
            at: split,
            tables: 0,
            ..*self
        };
        let (first, rest) = std::thread::scope(|scope| {
            let rest = scope.spawn(move || {
                let items = second.items(None).map(|(items, _)| items);
                (items, second.at, second.tables)
            });
            let first = self.items(Some(split));
            (first, rest.join())
        });
        let (mut items, stopped) = first?;
        if !stopped {
            // `split` was no item's start of this array: this thread read all of it.
            return Some(items);
        }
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
        };
        let split = reader.split_point().expect("a split");
        assert!(split > text.len() / 2 && text[split..].starts_with("{center="));
        assert!(
            reader
                .items(Some(split))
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

    #[test]
    fn a_guess_that_is_no_item_of_the_array_is_read_past() {
        // The lines that open inline tables are items of an array inside the array.
        let mut text = String::from("x = [\n[\n");
        for i in 0..200 {
            text += &format!("{{a = {i}, b = \"{}\"}},\n", "-".repeat(20));
        }
        text += "],\n1.5]\n";
        assert!(in_halves(&text).is_some());
        assert_eq!(in_halves(&text), on_one_thread(&text));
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
            };
            let split = reader.split_point().expect("a split");
            assert_eq!(reader.items_in_halves(split).is_some(), plain, "{room}");
        }
    }
}
