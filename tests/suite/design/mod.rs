//! The design constructions (`src/design/`): one module per construction.
mod free;
