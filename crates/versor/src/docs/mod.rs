//! The top layer, documentation: the guide through the lecture and the name tables for users
//! of other libraries. Doc modules only, with running examples.

pub mod axis_conventions;
pub mod coming_from;
pub mod guide;
pub mod hostile_input;
