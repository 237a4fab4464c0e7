//! The rotation core (`kaiten::rotation`): against the scipy fixtures and by properties.
//! One module per unit.

mod fixtures;
mod props;
