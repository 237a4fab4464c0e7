//! Helpers shared by the test crates, each included with `#[path = "../common/mod.rs"] mod
//! common;`: where the real data is and what its README.txt states (`data`), the built binary
//! run as a process (`cli`), seeded rotations and targets for IK (`ik`), and one test run alone
//! in a child process (`alone`).
#![allow(dead_code)] // each test crate uses a different part

pub mod alone;
pub mod cli;
pub mod data;
pub mod ik;
