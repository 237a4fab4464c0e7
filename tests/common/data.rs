//! Shared by the tests that read real data (mocap, FK, the Stanford scan): where it is, and the
//! table of its counts.

use std::path::PathBuf;

/// `rel` under the real-data directory (`$KAITEN_DATA_DIR`, default `../shared/data` from the
/// crate root), if it exists. `None` (with a note on stderr) when it is absent outside CI; a
/// panic under CI, so the data tests cannot skip there.
pub fn data_path(rel: &str) -> Option<PathBuf> {
    let root = std::env::var_os("KAITEN_DATA_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/data")));
    let path = root.join(rel);
    if path.exists() {
        return Some(path);
    }
    if std::env::var("CI").as_deref() == Ok("true") {
        panic!("real data {} is missing under CI", path.display());
    }
    eprintln!("skipping: real data {} is absent", path.display());
    None
}

/// The mocap data directory (`mocap` under [`data_path`]'s root).
pub fn mocap_dir() -> Option<PathBuf> {
    data_path("mocap")
}

/// A small valid BVH (a root with 6 channels, one ZXY joint, one End Site, 2 frames), the base
/// of the quirk and malformed-input cases. Line numbers: `Chest`'s CHANNELS is line 9, the two
/// frame lines are 19 and 20.
pub const SMALL_BVH: &str = "HIERARCHY
ROOT Hips
{
OFFSET 0 0 0
CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
JOINT Chest
{
OFFSET 0 5 0
CHANNELS 3 Zrotation Xrotation Yrotation
End Site
{
OFFSET 0 3 0
}
}
}
MOTION
Frames: 2
Frame Time: 0.0333333
0 10 0 0 0 0 0 0 0
1 10 0 10 20 30 5 0.5 -5
";

/// One BVH file of the data dir with the counts its README.txt states.
pub struct BvhFacts {
    pub file: &'static str,
    pub joints: usize,
    pub end_sites: usize,
    pub channels: usize,
    pub frames: usize,
    pub frame_time_secs: f32,
}

/// The BVH rows of `mocap/README.txt`'s summary table.
pub const BVH_FILES: [BvhFacts; 5] = [
    BvhFacts {
        file: "cmu_01_01_jumps.bvh",
        joints: 31,
        end_sites: 7,
        channels: 96,
        frames: 2752,
        frame_time_secs: 0.0083333,
    },
    BvhFacts {
        file: "cmu_05_06_dance.bvh",
        joints: 31,
        end_sites: 7,
        channels: 96,
        frames: 885,
        frame_time_secs: 0.008333,
    },
    BvhFacts {
        file: "cmu_131_01_walk_3dsmax.bvh",
        joints: 31,
        end_sites: 7,
        channels: 96,
        frames: 994,
        frame_time_secs: 0.0083333,
    },
    BvhFacts {
        file: "cmu_60_05_salsa_daz_scaled.bvh",
        joints: 43,
        end_sites: 14,
        channels: 132,
        frames: 1678,
        frame_time_secs: 0.008333,
    },
    BvhFacts {
        file: "bandai_dataset-1_walk_normal_001.bvh",
        joints: 22,
        end_sites: 5,
        channels: 132,
        frames: 195,
        frame_time_secs: 0.0333333,
    },
];

/// ASF/AMC pairs of the data dir with their frame counts.
pub const ASF_AMC_FILES: [(&str, &str, usize); 2] = [
    ("cmu_01.asf", "cmu_01_01.amc", 2751),
    ("cmu_11.asf", "cmu_11_01.amc", 597),
];

/// The first run of three or more English words in `text` outside `backquoted` spans (a file's
/// own tokens and keywords), or `None`: what a message translated into Japanese must not hold.
/// Identifiers and keywords of the formats (`OFFSET`, `End Site`, `Xposition`, `:root`) are one
/// or two words, so they pass; an English phrase of the readers has three or more.
pub fn english_run(text: &str) -> Option<String> {
    let outside: String = text.split('`').step_by(2).collect::<Vec<_>>().join(" ");
    let mut run: Vec<&str> = Vec::new();
    for word in outside.split_whitespace() {
        let word = word.trim_matches(|c: char| ",.;()".contains(c));
        if !word.is_empty() && word.chars().all(|c| c.is_ascii_alphabetic()) {
            run.push(word);
            if run.len() == 3 {
                return Some(run.join(" "));
            }
        } else {
            run.clear();
        }
    }
    None
}
