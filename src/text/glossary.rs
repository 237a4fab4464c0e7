//! One name per concept, in both languages: the talk's terms as every string table must write
//! them, and the variants it must not use. The catalogue's tests walk every string for the
//! forbidden variants (tests/stage/glossary.rs).
//!
//! The rotation vector is the one expmap of the app: the readouts and curves show axis × angle
//! (`RotVec`), and the quaternion log, axis × angle / 2, is named as its half wherever it is
//! shown (the playground's "quaternion log").

/// A concept's name in English and Japanese, and the names it must not go by.
#[derive(Clone, Copy, Debug)]
pub struct Term {
    /// The English name.
    pub en: &'static str,
    /// The Japanese name.
    pub ja: &'static str,
    /// Variants no English string may contain.
    pub not_en: &'static [&'static str],
    /// Variants no Japanese string may contain.
    pub not_ja: &'static [&'static str],
}

/// The talk's terms.
pub const GLOSSARY: &[Term] = &[
    Term {
        en: "quaternion",
        ja: "クォータニオン",
        not_en: &[],
        not_ja: &["四元数"],
    },
    Term {
        en: "built-in",
        ja: "内蔵",
        not_en: &["builtin"],
        not_ja: &["組み込み", "組込み"],
    },
    Term {
        en: "Lie splitting",
        ja: "リー分割法",
        not_en: &["Lie decomposition"],
        not_ja: &["分解法"],
    },
    Term {
        en: "Euler angles",
        ja: "オイラー角",
        not_en: &[],
        not_ja: &["オイラー 角", "オイラーアングル"],
    },
    Term {
        en: "rotation vector",
        ja: "回転ベクトル",
        not_en: &["half-angle log"],
        not_ja: &["半角の対数"],
    },
    Term {
        en: "threads",
        ja: "スレッド",
        not_en: &[],
        not_ja: &["rayon"],
    },
    Term {
        en: "unwrapped",
        ja: "アンラップした",
        not_en: &[],
        not_ja: &["連続化"],
    },
    Term {
        en: "joint",
        ja: "関節",
        not_en: &[],
        not_ja: &["ジョイント"],
    },
];
