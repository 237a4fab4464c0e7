//! Skinning: the twist rig against closed forms, the four methods' invariants, Alexa's
//! combination on both sides of the half turn, the f32 SIMD path against the f64 reference,
//! the GPU path against the reference, bad input, and `kaiten skin`.

mod bind;
mod body;
mod cli;
mod gpu;
mod methods;
mod rig;
mod simd;
