//! Animation on top of the motions (`kaiten::anim`): blend spaces and weights, PCA compression,
//! FK layouts, IK, smoothing.
//! One module per unit.

#[path = "../common/mod.rs"]
mod common;

mod blend_contacts;
mod blend_space;
mod blend_weights;
mod compression_cmu;
mod compression_memory;
mod compression_pca;
mod fk_layouts;
mod ik_robust;
mod ik_solver;
mod ik_success;
mod smoothing_cmu;
mod smoothing_filters;
