//! The design constructions (`src/design/`): one module per construction.

mod class3;
