//! The plain subset of TOML, read into a tree of values with their spans. Anything
//! outside the subset, or anything TOML would refuse, makes [`document`] return None.

mod halves;

use super::tables::{Header, close, insert};
use crate::scene::limits::MAX_TABLES;
use std::ops::Range;
use std::sync::atomic::{AtomicBool, Ordering};

/// A value and the bytes it was read from (as the `toml` crate spans it: a header table
/// by its header, any other value by its own text, quotes and brackets included).
#[derive(Debug, PartialEq)]
pub(super) struct Node<'t> {
    pub span: Span,
    pub value: Value<'t>,
}

/// Byte offsets in 32 bits: a node is a sixth smaller, and a document of 100,000 spheres
/// some 8 MB (the plain reader takes texts of up to 4 GiB; scenes are at most 16 MiB).
pub(super) type Span = Range<u32>;

/// The span of bytes `range` of a text the plain reader takes.
pub(super) fn span(range: Range<usize>) -> Span {
    range.start as u32..range.end as u32
}

impl Node<'_> {
    /// The bytes of the text the node was read from.
    pub fn bytes(&self) -> Range<usize> {
        self.span.start as usize..self.span.end as usize
    }
}

#[derive(Debug, PartialEq)]
pub(super) enum Value<'t> {
    Str(&'t str),
    Int(i64),
    Float(f64),
    Bool(bool),
    /// `tables`: made by `[[headers]]`, so further headers may add to it.
    Array {
        items: Vec<Node<'t>>,
        tables: bool,
    },
    /// `header`: made by a `[header]` (or as the root), so headers below it may add to it.
    Table {
        entries: Entries<'t>,
        header: bool,
    },
}

pub(super) type Entries<'t> = Vec<(&'t str, Node<'t>)>;

/// The document's root table.
pub(super) fn document(text: &str) -> Option<Entries<'_>> {
    document_halved_from(text, halves::HALVES_FROM)
}

/// [`document`], a top-level array read in halves on two threads when at least
/// `halves_from` bytes of the text follow its start.
pub(super) fn document_halved_from(text: &str, halves_from: usize) -> Option<Entries<'_>> {
    // Offsets in 32 bits (see Span).
    u32::try_from(text.len()).ok()?;
    let mut reader = Reader {
        text,
        bytes: text.as_bytes(),
        at: 0,
        depth: 0,
        tables: 0,
        halves_from,
        tries: halves::TRIES,
    };
    let mut root = Entries::new();
    // The table the key/value lines go into, and the header that opened it.
    let mut current = Entries::new();
    let mut header: Option<Header> = None;
    loop {
        reader.skip_blank();
        match reader.peek() {
            None => break,
            Some(b'\n') => reader.newline()?,
            Some(b'\r') => reader.newline()?,
            Some(b'#') => reader.comment()?,
            Some(b'[') => {
                let next = reader.header()?;
                match header.replace(next) {
                    Some(done) => close(&mut root, done, std::mem::take(&mut current))?,
                    None => root.append(&mut current),
                }
                reader.end_of_line()?;
            }
            Some(_) => {
                let (key, value) = reader.key_value()?;
                insert(&mut current, key, value)?;
                reader.end_of_line()?;
            }
        }
    }
    match header {
        Some(done) => close(&mut root, done, current)?,
        None => root.append(&mut current),
    }
    Some(root)
}

/// Arrays and inline tables nested deeper than this are left to the full reader (a
/// scene nests three deep at most), so that no text can overflow the stack.
const MAX_DEPTH: usize = 8;

struct Reader<'t> {
    text: &'t str,
    bytes: &'t [u8],
    at: usize,
    /// Arrays and inline tables open around the value being read.
    depth: usize,
    /// Tables opened so far (headers and inline tables), held to the scene's limit.
    tables: usize,
    /// A top-level array with at least this many bytes of text after its start is read
    /// in halves (see `halves`), while tries are left.
    halves_from: usize,
    tries: u8,
}

impl<'t> Reader<'t> {
    /// Count a table; past the limit give up (`limits::too_many_tables` locates it).
    fn open_table(&mut self) -> Option<()> {
        self.tables += 1;
        (self.tables <= MAX_TABLES).then_some(())
    }

    fn peek(&self) -> Option<u8> {
        self.bytes.get(self.at).copied()
    }

    fn expect(&mut self, byte: u8) -> Option<()> {
        (self.peek() == Some(byte)).then(|| self.at += 1)
    }

    /// Step over the bytes that `keep` takes, from here on.
    fn skip_while(&mut self, keep: impl Fn(u8) -> bool) {
        let rest = self.bytes.get(self.at..).unwrap_or_default();
        self.at += rest.iter().take_while(|&&b| keep(b)).count();
    }

    fn skip_blank(&mut self) {
        self.skip_while(|b| matches!(b, b' ' | b'\t'));
    }

    /// LF or CR LF; a lone CR is not a line end in TOML.
    fn newline(&mut self) -> Option<()> {
        if self.peek() == Some(b'\r') {
            self.at += 1;
        }
        self.expect(b'\n')
    }

    /// `#` to the end of the line, which must hold no control characters but tabs.
    fn comment(&mut self) -> Option<()> {
        while let Some(b) = self.peek() {
            match b {
                b'\n' | b'\r' => break,
                b'\t' => {}
                0..0x20 | 0x7f => return None,
                _ => {}
            }
            self.at += 1;
        }
        Some(())
    }

    /// After a value or header: blanks, maybe a comment, then the line's end.
    fn end_of_line(&mut self) -> Option<()> {
        self.skip_blank();
        match self.peek() {
            None => Some(()),
            Some(b'#') => self.comment(),
            Some(b'\n' | b'\r') => self.newline(),
            Some(_) => None,
        }
    }

    /// Blanks, line ends and comments, as arrays allow between their items.
    fn skip_space(&mut self) -> Option<()> {
        loop {
            self.skip_blank();
            match self.peek() {
                Some(b'#') => self.comment()?,
                Some(b'\n' | b'\r') => self.newline()?,
                _ => return Some(()),
            }
        }
    }

    /// A bare key: letters, digits, `_` and `-` (quoted and dotted keys are not plain).
    fn key(&mut self) -> Option<&'t str> {
        let start = self.at;
        self.skip_while(|b| matches!(b, b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'_' | b'-'));
        (self.at > start).then(|| &self.text[start..self.at])
    }

    /// `key = value`.
    fn key_value(&mut self) -> Option<(&'t str, Node<'t>)> {
        let key = self.key()?;
        self.skip_blank();
        self.expect(b'=')?;
        self.skip_blank();
        Some((key, self.value()?))
    }

    fn header(&mut self) -> Option<Header<'t>> {
        let start = self.at;
        self.expect(b'[')?;
        self.open_table()?;
        let array = self.expect(b'[').is_some();
        let mut path = Vec::new();
        loop {
            // No scene's header has more keys than this; a long one would make tables
            // as deeply nested as it is long.
            if path.len() == MAX_DEPTH {
                return None;
            }
            self.skip_blank();
            let start = self.at;
            path.push((self.key()?, start..self.at));
            self.skip_blank();
            if self.expect(b'.').is_none() {
                break;
            }
        }
        self.expect(b']')?;
        if array {
            self.expect(b']')?;
        }
        Some(Header {
            path,
            span: start..self.at,
            array,
        })
    }

    fn value(&mut self) -> Option<Node<'t>> {
        let start = self.at;
        let value = match self.peek()? {
            b'"' | b'\'' => Value::Str(self.string()?),
            b'[' | b'{' if self.depth == MAX_DEPTH => return None,
            b'[' => self.nested(Self::array)?,
            b'{' => self.nested(Self::inline_table)?,
            _ => self.scalar()?,
        };
        Some(Node {
            span: span(start..self.at),
            value,
        })
    }

    /// A one-line string without escapes, in double or single quotes.
    fn string(&mut self) -> Option<&'t str> {
        let quote = self.peek()?;
        self.at += 1;
        let start = self.at;
        loop {
            match self.peek()? {
                b if b == quote => break,
                b'\\' if quote == b'"' => return None,
                b'\t' => {}
                0..0x20 | 0x7f => return None,
                _ => {}
            }
            self.at += 1;
        }
        let content = &self.text[start..self.at];
        self.at += 1;
        // `""` followed by a quote opens a multi-line string.
        if content.is_empty() && self.peek() == Some(quote) {
            return None;
        }
        Some(content)
    }

    /// An array or inline table, one level deeper.
    fn nested(&mut self, read: fn(&mut Self) -> Option<Value<'t>>) -> Option<Value<'t>> {
        self.depth += 1;
        let value = read(self);
        self.depth -= 1;
        value
    }

    fn array(&mut self) -> Option<Value<'t>> {
        self.expect(b'[')?;
        // A key's own array (a generated scene's 100,000 spheres) may be read in halves.
        let items = match (self.depth == 1).then(|| self.split_point()).flatten() {
            Some(split) => self.items_in_halves(split)?,
            None => self.items(None, None)?.0,
        };
        Some(Value::Array {
            items,
            tables: false,
        })
    }

    /// An array's items from here to its `]`, or (true) to the item that begins at byte
    /// `stop`, if one does; None at a fault, or once `called_off` is set.
    fn items(
        &mut self,
        stop: Option<usize>,
        called_off: Option<&AtomicBool>,
    ) -> Option<(Vec<Node<'t>>, bool)> {
        let mut items = Vec::new();
        loop {
            if called_off.is_some_and(|c| c.load(Ordering::Relaxed)) {
                return None;
            }
            self.skip_space()?;
            if Some(self.at) == stop {
                return Some((items, true));
            }
            if self.expect(b']').is_some() {
                break;
            }
            items.push(self.value()?);
            self.skip_space()?;
            if self.expect(b',').is_none() {
                self.expect(b']')?;
                break;
            }
        }
        Some((items, false))
    }

    /// `{ k = v, ... }` on one line, without a trailing comma.
    fn inline_table(&mut self) -> Option<Value<'t>> {
        self.expect(b'{')?;
        self.open_table()?;
        let mut entries = Entries::new();
        self.skip_blank();
        if self.expect(b'}').is_none() {
            loop {
                self.skip_blank();
                let (key, value) = self.key_value()?;
                insert(&mut entries, key, value)?;
                self.skip_blank();
                if self.expect(b',').is_none() {
                    self.expect(b'}')?;
                    break;
                }
            }
        }
        Some(Value::Table {
            entries,
            header: false,
        })
    }

    /// A boolean, or a decimal integer or float: `[+-](0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?`.
    /// Underscores, other bases, inf, nan and dates are not plain.
    fn scalar(&mut self) -> Option<Value<'t>> {
        let start = self.at;
        self.skip_while(|b| {
            matches!(b, b'0'..=b'9' | b'a'..=b'z' | b'A'..=b'Z' | b'+' | b'-' | b'.' | b'_' | b':')
        });
        let word = &self.text[start..self.at];
        match word {
            "true" => return Some(Value::Bool(true)),
            "false" => return Some(Value::Bool(false)),
            _ => {}
        }
        if !number_shape(word.as_bytes())? {
            return word.parse().ok().map(Value::Int);
        }
        word.parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .map(Value::Float)
    }
}

/// Whether `word` is written as a float (true) or an integer (false), if it is a plain
/// TOML number at all: `[+-](0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?`, in one pass.
fn number_shape(word: &[u8]) -> Option<bool> {
    let mut at = usize::from(matches!(word.first(), Some(b'+' | b'-')));
    // The digits from `at` on: how many.
    let digits = |at: &mut usize| {
        let start = *at;
        while word.get(*at).is_some_and(u8::is_ascii_digit) {
            *at += 1;
        }
        *at - start
    };
    let whole = at;
    let whole_digits = digits(&mut at);
    if whole_digits == 0 || (whole_digits > 1 && word[whole] == b'0') {
        return None;
    }
    let mut float = false;
    if word.get(at) == Some(&b'.') {
        at += 1;
        (digits(&mut at) > 0).then_some(())?;
        float = true;
    }
    if matches!(word.get(at), Some(b'e' | b'E')) {
        at += 1;
        at += usize::from(matches!(word.get(at), Some(b'+' | b'-')));
        (digits(&mut at) > 0).then_some(())?;
        float = true;
    }
    (at == word.len()).then_some(float)
}
