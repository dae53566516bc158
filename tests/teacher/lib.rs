//! A teacher's crate that holds only tests: `../teaching_example.rs`.
