//! The one list of what the talk shows, in its order: the title, Part 1 (quiz, playground,
//! orientation, interpolation, composition, averaging), Part 2 (fk-speed, ik, blend-space,
//! skinning, smoothing, compression, rigid-body, motion, then the claims screen: the talk's claims checked
//! on the clip), the conclusion and the references. It feeds the sidebar, the arrows and digit
//! keys, the presenter's window (order, notes, minutes), `kaiten --demo ID`, `kaiten shot`
//! and `kaiten record` (`--demo`, `--all`), the string catalogue and the tests. A new demo is
//! its file (exporting `ENTRY`) and one line here, at its place in the talk.

use super::demo::Talk;
use super::{
    averaging, blend_space, claims, composition, compression, fk_speed, ik, interpolation, motion,
    orientation, playground, quiz, rigid_body, screens, skinning, smoothing,
};

/// The whole talk, in its order.
pub const REGISTRY: Talk = Talk(&[
    screens::TITLE,
    screens::PART1,
    quiz::ENTRY,
    playground::ENTRY,
    orientation::ENTRY,
    interpolation::ENTRY,
    composition::ENTRY,
    averaging::ENTRY,
    screens::PART2,
    fk_speed::ENTRY,
    ik::ENTRY,
    blend_space::ENTRY,
    skinning::ENTRY,
    smoothing::ENTRY,
    compression::ENTRY,
    rigid_body::ENTRY,
    motion::ENTRY,
    claims::ENTRY,
    screens::CONCLUSION,
    screens::REFERENCES,
]);
