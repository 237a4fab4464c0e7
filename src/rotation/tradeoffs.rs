//! The talk's comparison of the five representations, as data for the UI and the README.
//!
//! Sizes and multiply counts are the talk's. Addition counts are not in the talk; they are
//! counted here for the textbook algorithms the multiply counts belong to: matrix product
//! (27 mul, 18 add), Hamilton product (16 mul, 12 add), matrix × vector (9 mul, 6 add), and
//! q·(v, 0)·q* with the zero and discarded terms skipped (12 + 12 mul, 8 + 9 add).

/// What a representation describes (the talk's orientation vs rotation distinction).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Describes {
    /// A pose: bounded, one value per pose up to sign (matrix, quaternion); also rotations of
    /// less than half a turn.
    Orientation,
    /// A motion: unbounded and scalable (540° is not 180°); also angular velocity and
    /// acceleration.
    Rotation,
}

/// Cost of an operation done directly in a representation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cost {
    /// Exact, with this many scalar multiplies and additions.
    Exact {
        /// Multiplications.
        multiplies: u32,
        /// Additions and subtractions.
        adds: u32,
    },
    /// Only approximate (expmap composition by adding logs), with this many additions.
    Approximate {
        /// Additions.
        adds: u32,
    },
    /// Not done directly: convert to another representation first.
    ViaOtherForm,
}

/// One row of the talk's table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Representation {
    /// Display name.
    pub name: &'static str,
    /// Floats stored.
    pub floats: u32,
    /// Orientation or rotation.
    pub describes: Describes,
    /// Composing two rotations.
    pub compose: Cost,
    /// Rotating a vector.
    pub rotate_vector: Cost,
    /// Interpolating two orientations, in the talk's words.
    pub interpolation: &'static str,
    /// Blending Σ weight × orientation, in the talk's words.
    pub blending: &'static str,
}

/// The five representations of the talk, in its order.
pub const TABLE: [Representation; 5] = [
    Representation {
        name: "matrix",
        floats: 9,
        describes: Describes::Orientation,
        compose: Cost::Exact {
            multiplies: 27,
            adds: 18,
        },
        rotate_vector: Cost::Exact {
            multiplies: 9,
            adds: 6,
        },
        interpolation: "poor (needs re-orthonormalising)",
        blending: "rough: weighted sum, then re-orthonormalise",
    },
    Representation {
        name: "quaternion",
        floats: 4,
        describes: Describes::Orientation,
        compose: Cost::Exact {
            multiplies: 16,
            adds: 12,
        },
        rotate_vector: Cost::Exact {
            multiplies: 24,
            adds: 17,
        },
        interpolation: "exact (SLERP)",
        blending: "rough: weighted sum, then normalise; better with expmap: q1·exp(Σ aᵢ·log(q1⁻¹qᵢ))",
    },
    Representation {
        name: "Euler angles",
        floats: 3,
        describes: Describes::Rotation,
        compose: Cost::ViaOtherForm,
        rotate_vector: Cost::ViaOtherForm,
        interpolation: "poor (order-dependent, gimbal lock)",
        blending: "poor",
    },
    Representation {
        name: "axis-angle",
        floats: 4,
        describes: Describes::Rotation,
        compose: Cost::ViaOtherForm,
        rotate_vector: Cost::ViaOtherForm,
        interpolation: "poor",
        blending: "poor",
    },
    Representation {
        name: "expmap",
        floats: 3,
        describes: Describes::Rotation,
        compose: Cost::Approximate { adds: 3 },
        rotate_vector: Cost::ViaOtherForm,
        interpolation: "approximate (3 additions)",
        blending: "rough: weighted sum of logs",
    },
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::{AxisAngle, LogQuat, RotVec};
    use glam::{DMat3, DQuat};
    use std::mem::size_of;

    /// The table's sizes are the sizes of kaiten's own types (in f64s), so the table cannot drift
    /// from the code it describes.
    #[test]
    fn float_counts_match_the_types() {
        let floats = |bytes: usize| (bytes / size_of::<f64>()) as u32;
        let sizes = [
            floats(size_of::<DMat3>()),
            floats(size_of::<DQuat>()),
            floats(size_of::<glam::DVec3>()),
            floats(size_of::<AxisAngle>()),
            floats(size_of::<RotVec>()),
        ];
        let table: Vec<u32> = TABLE.iter().map(|r| r.floats).collect();
        assert_eq!(table, sizes);
        assert_eq!(floats(size_of::<LogQuat>()), TABLE[4].floats);
    }
}
