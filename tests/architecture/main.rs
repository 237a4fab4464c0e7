//! The shape of the code: the library's import graph has no circle, and the newcomer's page
//! (docs/viewer.md, "Adding a demo") names code that exists.

mod docs;
mod imports;
