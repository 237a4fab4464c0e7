//! Every word the claim rows and the `claims` screen show, English with its Japanese, in one
//! place: when the string table lands each [`Text`] becomes one of its entries. Until then
//! [`Text::fill`] gives the English. `{name}` marks a value filled in.

/// One human-facing string in both languages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Text {
    /// English.
    pub en: &'static str,
    /// Japanese.
    pub ja: &'static str,
}

impl Text {
    /// Both languages.
    pub const fn new(en: &'static str, ja: &'static str) -> Self {
        Self { en, ja }
    }

    /// The English with each `{name}` of `values` replaced by its value.
    pub fn fill(&self, values: &[(&str, String)]) -> String {
        values.iter().fold(self.en.to_string(), |s, (name, value)| {
            s.replace(&format!("{{{name}}}"), value)
        })
    }
}

// Verdicts and the screen.
pub const HOLDS: Text = Text::new("holds", "成り立つ");
pub const CONDITIONAL: Text = Text::new("conditional", "条件付き");
pub const DOES_NOT_HOLD: Text = Text::new("does not hold", "成り立たない");
pub const SCREEN_TITLE: Text = Text::new("Claims, checked", "講演の主張を検証する");
pub const SCREEN_INTRO: Text = Text::new(
    "Every claim of the talk measured on the clip on show (drop a .bvh or .amc to change it), with the thresholds each verdict is read against.",
    "講演の各主張を表示中のクリップで測定し、判定に使った閾値とともに示します（.bvh / .amc をドロップで切り替え）。",
);
pub const SCREEN_CLIP: Text = Text::new("clip: {name}", "クリップ: {name}");
pub const SCREEN_RUNNING: Text = Text::new("measuring", "測定中");
pub const COLUMN_CLAIM: Text = Text::new("claim", "主張");
pub const COLUMN_FIGURES: Text = Text::new("measured", "測定値");
pub const COLUMN_VERDICT: Text = Text::new("verdict", "判定");
pub const COLUMN_WHY: Text = Text::new("why / when", "理由・条件");
pub const THRESHOLDS: Text = Text::new("thresholds", "閾値");
pub const TIMING_HIDDEN: Text = Text::new("(timing)", "（計測値）");
pub const BUILTIN_SKELETON: Text = Text::new(
    "the built-in skeleton (this one has no LeftArm and LeftHand)",
    "内蔵スケルトン（このスケルトンには LeftArm と LeftHand がない）",
);

// Composition.
pub const COMPOSITION_CLAIM: Text = Text::new(
    "Composing rotation matrices or quaternions depends on the order; composing by expmap addition does not.",
    "回転行列やクォータニオンの合成は順序に依存するが、指数写像 (expmap) の加算による合成は順序に依存しない。",
);
pub const COMPOSITION_INPUT: Text = Text::new(
    "the composition demo's pair: 75° about X and 75° about Y",
    "合成デモの組: X 軸まわり 75° と Y 軸まわり 75°",
);
pub const MATRIX_ORDER_GAP: Text =
    Text::new("matrices: R0·R1 vs R1·R0", "回転行列: R0·R1 と R1·R0 の差");
pub const QUAT_ORDER_GAP: Text = Text::new(
    "quaternions: q0·q1 vs q1·q0",
    "クォータニオン: q0·q1 と q1·q0 の差",
);
pub const SUM_ORDER_GAP: Text = Text::new(
    "expmap sum: exp(log q0 + log q1) vs exp(log q1 + log q0)",
    "expmap の和: 順序を入れ替えた差",
);
pub const ORDER_MATTERS_ABOVE: Text = Text::new("order matters above", "これを超えると順序依存");
pub const ORDER_FREE_BELOW: Text =
    Text::new("order-free at or below", "これ以下なら順序に依存しない");
pub const COMPOSITION_WHY_HOLDS: Text = Text::new(
    "The two products differ by {gap}°; the sum is the same either way (a sum of vectors commutes).",
    "二つの積は {gap}° 異なるが、和はどちらの順でも同じ（ベクトルの和は可換）。",
);
pub const COMPOSITION_WHY_NOT: Text = Text::new(
    "The products differ by {gap}° and the sums by {sum_gap}°.",
    "積の差は {gap}°、和の差は {sum_gap}°。",
);

// Expmap addition error.
pub const EXPMAP_ADD_CLAIM: Text = Text::new(
    "Expmap addition approximates composition, q0·q1 ≈ exp(log q0 + log q1): the error grows with the angles and vanishes at 0.",
    "指数写像の加算 exp(log q0 + log q1) は合成 q0·q1 の近似で、誤差は角度とともに増え、0 で消える。",
);
pub const EXPMAP_ADD_INPUT: Text = Text::new(
    "the composition demo's axes (X and Y), both angles swept together from 0° to 180°",
    "合成デモの軸（X と Y）、両方の角度を 0° から 180° まで同時に変化",
);
pub const ADD_ERROR_AT_0: Text = Text::new("error at 0°", "0° での誤差");
pub const ADD_ERROR_AT_1: Text = Text::new("error at 1°", "1° での誤差");
pub const ADD_ERROR_AT_75: Text =
    Text::new("error at 75° (the demo's pair)", "75° での誤差（デモの組）");
pub const ADD_ERROR_EXPONENT: Text = Text::new(
    "growth exponent near 0 (log2 of error(2°)/error(1°))",
    "0 付近の増加の次数（log2 誤差(2°)/誤差(1°)）",
);
pub const ADD_GROWS_UP_TO: Text =
    Text::new("grows monotonically up to", "単調に増加する範囲の上限");
pub const VANISHES_BELOW: Text =
    Text::new("vanishes: error at 0° at most", "消える: 0° での誤差の上限");
pub const ADD_SWEEP_X: Text = Text::new("angle of each rotation", "各回転の角度");
pub const ADD_SWEEP_ERROR: Text = Text::new("sum vs q0·q1", "和と q0·q1 の差");
pub const EXPMAP_ADD_WHY_HOLDS: Text = Text::new(
    "0 at 0°, then second order (exponent {exponent}): {at75}° at the demo's 75° and growing all the way to 180°.",
    "0° で 0、その後は二次（次数 {exponent}）で増え、デモの 75° で {at75}°、180° まで増え続ける。",
);
pub const EXPMAP_ADD_WHY_CONDITIONAL: Text = Text::new(
    "0 at 0° and second order near it (exponent {exponent}), but it grows only up to {up_to}°: past that the error falls again.",
    "0° で 0、付近では二次（次数 {exponent}）だが、増えるのは {up_to}° まで。それ以降は誤差が再び減る。",
);
pub const EXPMAP_ADD_WHY_NOT: Text = Text::new(
    "The error at 0° is {at0}°: it does not vanish.",
    "0° での誤差が {at0}° で、消えない。",
);

// Interpolation.
pub const INTERPOLATION_INPUT: Text = Text::new(
    "the interpolation demo's keys: XYZ (−30°, 40°, 10°) to (140°, 0°, −140°)",
    "補間デモのキー: XYZ (−30°, 40°, 10°) から (140°, 0°, −140°)",
);
pub const SLERP_CLAIM: Text = Text::new(
    "Only SLERP interpolates two orientations at constant angular speed.",
    "二つの姿勢を一定の角速度で補間するのは SLERP だけである。",
);
pub const SPEED_SPREAD_SLERP: Text = Text::new(
    "slerp: speed spread (max − min) / mean",
    "slerp: 角速度のばらつき（最大 − 最小）/ 平均",
);
pub const SPEED_SPREAD_NLERP: Text = Text::new("nlerp: speed spread", "nlerp: 角速度のばらつき");
pub const SPEED_SPREAD_EULER: Text = Text::new(
    "linear Euler: speed spread",
    "オイラー角の線形補間: 角速度のばらつき",
);
pub const SPEED_SPREAD_EXPMAP: Text = Text::new(
    "linear expmap: speed spread",
    "expmap の線形補間: 角速度のばらつき",
);
pub const CONSTANT_SPEED_BELOW: Text =
    Text::new("constant speed: spread at most", "一定速度: ばらつきの上限");
pub const SLERP_WHY_HOLDS: Text = Text::new(
    "Slerp's speed is flat; the others vary by {least}% or more along the way.",
    "slerp の角速度は一定で、他の方法は途中で {least}% 以上変化する。",
);
pub const SLERP_WHY_NOT: Text = Text::new(
    "Slerp's spread is {slerp}% and the least of the others' {least}%.",
    "slerp のばらつきは {slerp}%、他の方法の最小は {least}%。",
);
pub const EULER_ARC_CLAIM: Text = Text::new(
    "Linear interpolation of Euler angles leaves the great arc between the two orientations.",
    "オイラー角の線形補間は、二つの姿勢を結ぶ大円弧から外れる。",
);
pub const EULER_ARC_INPUT: Text = Text::new(
    "the interpolation demo's keys, and every joint of this clip with keys {key_secs} s apart",
    "補間デモのキーと、このクリップの全関節（キー間隔 {key_secs} 秒）",
);
pub const EULER_OFF_ARC: Text = Text::new(
    "linear Euler: off the arc (demo keys)",
    "オイラー角の線形補間: 大円弧からのずれ（デモのキー）",
);
pub const EXPMAP_OFF_ARC: Text = Text::new(
    "linear expmap: off the arc (demo keys)",
    "expmap の線形補間: 大円弧からのずれ（デモのキー）",
);
pub const NLERP_OFF_ARC: Text = Text::new(
    "nlerp: off the arc (demo keys)",
    "nlerp: 大円弧からのずれ（デモのキー）",
);
pub const CLIP_EULER_OFF_ARC: Text = Text::new(
    "linear Euler on this clip: largest distance from the arc",
    "このクリップでのオイラー角の線形補間: 大円弧からの最大のずれ",
);
pub const LEAVES_ARC_ABOVE: Text =
    Text::new("leaves the arc above", "これを超えると大円弧から外れる");
pub const EULER_ARC_WHY_HOLDS: Text = Text::new(
    "{demo}° off on the demo's keys and up to {clip}° on this clip's; slerp and nlerp stay on the arc.",
    "デモのキーで {demo}°、このクリップで最大 {clip}° 外れる。slerp と nlerp は大円弧上にある。",
);
pub const EULER_ARC_WHY_CONDITIONAL: Text = Text::new(
    "{demo}° off on the demo's keys, but only {clip}° on this clip's: keys this close are nearly on the arc anyway.",
    "デモのキーでは {demo}° 外れるが、このクリップでは {clip}° だけ。キーが近ければほぼ大円弧上にある。",
);
pub const EULER_ARC_WHY_NOT: Text = Text::new(
    "Only {demo}° off on the demo's keys.",
    "デモのキーでのずれは {demo}° だけ。",
);

// Blending.
pub const BLEND_MATRIX_CLAIM: Text = Text::new(
    "The quaternion + expmap blend q1·exp(Σ aᵢ log(q1⁻¹qᵢ)) is more accurate than the weighted sum of rotation matrices, normalised.",
    "クォータニオン＋expmap によるブレンド q1·exp(Σ aᵢ log(q1⁻¹qᵢ)) は、回転行列の重み付き和の正規化より正確である。",
);
pub const BLEND_QUAT_CLAIM: Text = Text::new(
    "The quaternion + expmap blend q1·exp(Σ aᵢ log(q1⁻¹qᵢ)) is more accurate than the weighted sum of quaternions, normalised.",
    "クォータニオン＋expmap によるブレンドは、クォータニオンの重み付き和の正規化より正確である。",
);
pub const BLEND_EXPMAP_CLAIM: Text = Text::new(
    "The quaternion + expmap blend q1·exp(Σ aᵢ log(q1⁻¹qᵢ)) is more accurate than the weighted sum of expmaps taken about the identity.",
    "クォータニオン＋expmap によるブレンドは、単位元まわりの expmap の重み付き和より正確である。",
);
pub const BLEND_INPUT: Text = Text::new(
    "the averaging demo's presets, and every joint of this clip blending its rotations at frames {frames} (equal weights); error = angle from the Karcher mean",
    "平均化デモのプリセットと、このクリップの全関節でフレーム {frames} の回転をブレンド（等しい重み）。誤差はカルチャー平均からの角度",
);
pub const TALK_SPREAD: Text = Text::new(
    "talk's blend: widely spread preset",
    "講演のブレンド: 広く散らばったプリセット",
);
pub const ROUGH_SPREAD: Text = Text::new(
    "rough blend: widely spread preset",
    "簡易ブレンド: 広く散らばったプリセット",
);
pub const TALK_MODERATE: Text = Text::new(
    "talk's blend: moderate preset",
    "講演のブレンド: 中程度のプリセット",
);
pub const ROUGH_MODERATE: Text = Text::new(
    "rough blend: moderate preset",
    "簡易ブレンド: 中程度のプリセット",
);
pub const TALK_CLIP_MAX: Text = Text::new(
    "talk's blend: worst joint of this clip",
    "講演のブレンド: このクリップで最悪の関節",
);
pub const ROUGH_CLIP_MAX: Text = Text::new(
    "rough blend: worst joint of this clip",
    "簡易ブレンド: このクリップで最悪の関節",
);
pub const ROUGH_WINS_JOINTS: Text = Text::new(
    "joints of this clip where the rough blend is closer",
    "このクリップで簡易ブレンドの方が近い関節の数",
);
pub const TALK_WINS_JOINTS: Text = Text::new(
    "joints of this clip where the talk's blend is closer",
    "このクリップで講演のブレンドの方が近い関節の数",
);
pub const TIE_BELOW: Text = Text::new("a tie: errors within", "引き分け: 誤差の差がこれ以内");
pub const BLEND_SWEEP_X: Text = Text::new(
    "spread of the widely spread preset (largest angle from key 1)",
    "広く散らばったプリセットの広がり（キー 1 からの最大角度）",
);
pub const BLEND_SWEEP_TALK: Text = Text::new(
    "talk's blend vs Karcher",
    "講演のブレンドとカルチャー平均の差",
);
pub const BLEND_SWEEP_ROUGH: Text =
    Text::new("rough blend vs Karcher", "簡易ブレンドとカルチャー平均の差");
pub const BLEND_WHY_HOLDS: Text = Text::new(
    "Never farther from the Karcher mean than the rough blend: closer on {presets} of 3 presets{note} and on {talk_wins} of this clip's moving joints.",
    "簡易ブレンドよりカルチャー平均から遠くなることはない。3 つのプリセットのうち {presets} つ{note}、このクリップの動く関節のうち {talk_wins} 関節でより近い。",
);
pub const BLEND_WHY_CONDITIONAL: Text = Text::new(
    "Closer on {talk_wins} of this clip's moving joints and {presets} of 3 presets; the rough blend is closer {where}{crossover}.",
    "このクリップの動く関節のうち {talk_wins} 関節と 3 つのプリセットのうち {presets} つで講演のブレンドが近い。簡易ブレンドの方が近いのは: {where}{crossover}。",
);
pub const BLEND_WHY_NOT: Text = Text::new(
    "Never closer here: {where}.",
    "ここでは一度も近くならない: {where}。",
);
pub const BLEND_WHERE_SPREAD: Text =
    Text::new("on the widely spread preset", "広く散らばったプリセット");
pub const BLEND_WHERE_MODERATE: Text = Text::new("on the moderate preset", "中程度のプリセット");
pub const BLEND_WHERE_CLOSE: Text = Text::new("on the close preset", "近いプリセット");
pub const BLEND_WHERE_JOINTS: Text =
    Text::new("on {n} of this clip's joints", "このクリップの {n} 関節");
pub const BLEND_WHERE_EQUAL: Text = Text::new(
    " (their key 1 is the identity, where the two forms are the same)",
    "（キー 1 が単位元で、そこでは二つの式は一致する）",
);
pub const BLEND_CROSSOVER: Text = Text::new(
    " (on the preset, past a spread of {angle}°)",
    "（プリセットでは広がり {angle}° 以上）",
);

// Gimbal lock.
pub const GIMBAL_CLAIM: Text = Text::new(
    "Euler angles lose a degree of freedom at gimbal lock; expmap does not.",
    "オイラー角はジンバルロックで自由度を一つ失うが、expmap は失わない。",
);
pub const GIMBAL_INPUT: Text = Text::new(
    "every one of the 24 conventions at its lock (middle angle ±90°, or 0° for proper orders), and every joint-frame of this clip in its own channel order",
    "24 通りの規約それぞれのロック点（中央の角度 ±90°、対称な順序では 0°）と、このクリップの全関節・全フレーム（ファイルのチャンネル順）",
);
pub const GIMBAL_OUTER_AXES: Text = Text::new(
    "Euler at lock: angle between the first and third turning axes (largest over conventions)",
    "ロック時のオイラー角: 第 1 と第 3 の回転軸のなす角（全規約で最大）",
);
pub const GIMBAL_EXPMAP_SIGMA: Text = Text::new(
    "expmap at the same rotations: smallest singular value of the map to angular velocity",
    "同じ回転での expmap: 角速度への写像の最小特異値",
);
pub const GIMBAL_CLIP_CLOSEST: Text = Text::new(
    "this clip: closest approach to lock (first/third axes apart)",
    "このクリップ: ロックへの最接近（第 1・第 3 軸のなす角）",
);
pub const GIMBAL_CLIP_NEAR: Text = Text::new(
    "this clip: joint-frames near lock",
    "このクリップ: ロック付近の関節・フレームの割合",
);
pub const LOCKED_BELOW: Text = Text::new(
    "a degree of freedom lost: axes apart at most",
    "自由度の喪失: 軸のなす角の上限",
);
pub const FULL_RANK_ABOVE: Text = Text::new(
    "no loss: smallest singular value at least",
    "喪失なし: 最小特異値の下限",
);
pub const NEAR_LOCK_BELOW: Text = Text::new(
    "near lock: axes apart below",
    "ロック付近: 軸のなす角がこれ未満",
);
pub const GIMBAL_WHY_HOLDS: Text = Text::new(
    "At lock the first and third axes coincide (rank 2) while expmap keeps full rank (σ ≥ {sigma}); this clip comes within {closest}° of lock in its own channel order.",
    "ロック時には第 1 軸と第 3 軸が一致して階数 2 になるが、expmap は最大階数を保つ（σ ≥ {sigma}）。このクリップはファイルのチャンネル順でロックまで {closest}° に近づく。",
);
pub const GIMBAL_WHY_NOT: Text = Text::new(
    "At lock the axes are {axes}° apart and expmap's smallest singular value is {sigma}.",
    "ロック時の軸のなす角は {axes}°、expmap の最小特異値は {sigma}。",
);

// FK.
pub const FK_BYTES_CLAIM: Text = Text::new(
    "A joint pose as vector3 + quaternion (7 floats) is smaller than a 4×4 matrix (16 floats).",
    "関節の姿勢はベクトル3＋クォータニオン（7 要素）の方が 4×4 行列（16 要素）より小さい。",
);
pub const FK_INPUT: Text = Text::new(
    "this clip's skeleton ({joints} joints)",
    "このクリップのスケルトン（{joints} 関節）",
);
pub const MAT4_BYTES: Text =
    Text::new("4×4 matrix: bytes per pose", "4×4 行列: 1 ポーズのバイト数");
pub const VEC_QUAT_BYTES: Text = Text::new(
    "vector3 + quaternion: bytes per pose",
    "ベクトル3＋クォータニオン: 1 ポーズのバイト数",
);
pub const SOA_BYTES: Text = Text::new(
    "vector3 + quaternion, SoA: bytes per pose",
    "ベクトル3＋クォータニオン（SoA）: 1 ポーズのバイト数",
);
pub const SMALLER_BELOW: Text = Text::new(
    "smaller: vector3 + quaternion / matrix below",
    "小さい: ベクトル3＋クォータニオン / 行列がこれ未満",
);
pub const FK_BYTES_WHY_HOLDS: Text = Text::new(
    "{vq} vs {mat4} bytes per pose: 7 floats padded to 8 by glam's aligned quaternion, against 16.",
    "1 ポーズ {vq} バイト対 {mat4} バイト。7 要素は glam のアラインされたクォータニオンで 8 に詰められ、行列は 16。",
);
pub const FK_BYTES_WHY_NOT: Text = Text::new(
    "{vq} vs {mat4} bytes per pose.",
    "1 ポーズ {vq} バイト対 {mat4} バイト。",
);
pub const FK_SPEED_CLAIM: Text = Text::new(
    "Forward kinematics is faster with vector3 + quaternion poses than with 4×4 matrices.",
    "順運動学 (FK) はベクトル3＋クォータニオンの方が 4×4 行列より速い。",
);
pub const FK_SPEED_INPUT: Text = Text::new(
    "this clip, {frames} frames per pass, medians of {samples} interleaved samples ({profile} build)",
    "このクリップ、1 回 {frames} フレーム、交互に計測した {samples} 回の中央値（{profile} ビルド）",
);
pub const MAT4_US: Text = Text::new("4×4 matrix: µs per pass", "4×4 行列: 1 回あたりの µs");
pub const VEC_QUAT_US: Text = Text::new(
    "vector3 + quaternion: µs per pass",
    "ベクトル3＋クォータニオン: 1 回あたりの µs",
);
pub const SOA_US: Text = Text::new(
    "vector3 + quaternion, SoA: µs per pass",
    "ベクトル3＋クォータニオン（SoA）: 1 回あたりの µs",
);
pub const FASTER_ABOVE: Text = Text::new(
    "faster: matrix time / vector3 + quaternion time above",
    "速い: 行列の時間 / ベクトル3＋クォータニオンの時間がこれを超える",
);
pub const FK_SPEED_WHY_HOLDS: Text = Text::new(
    "{speedup}× the matrix speed here (SoA {soa}×); a timing of this machine and build.",
    "ここでは行列の {speedup} 倍の速さ（SoA は {soa} 倍）。このマシンとビルドでの計測値。",
);
pub const FK_SPEED_WHY_NOT: Text = Text::new(
    "Only {speedup}× the matrix speed here: the quaternion chain costs more arithmetic; laid out SoA it is {soa}×. A timing of this machine and build.",
    "ここでは行列の {speedup} 倍にとどまる。クォータニオンの連鎖は演算が多い。SoA 配置なら {soa} 倍。このマシンとビルドでの計測値。",
);
pub const FK_SPEED_WHY_UNTIMED: Text = Text::new(
    "Not timed in this run (deterministic mode); the speed depends on the machine, the build and the memory layout.",
    "この実行では計測していない（決定的モード）。速度はマシン、ビルド、メモリ配置に依存する。",
);
pub const FK_SPEED_WHY_DEBUG: Text = Text::new(
    "Timed in a debug build, which says nothing about speed: run a release build.",
    "デバッグビルドで計測したため速度の判断はできない。リリースビルドで実行すること。",
);

// IK.
pub const IK_CLAIM: Text = Text::new(
    "Jacobian IK parameterised by Euler angles stalls in the gimbal trap, where expmap converges.",
    "オイラー角で表したヤコビアン IK はジンバルの罠で止まるが、expmap では収束する。",
);
pub const IK_INPUT: Text = Text::new(
    "the gimbal trap on {skeleton}: shoulder at Euler middle angle 90°, hand pulled 40° about the lost axis",
    "{skeleton} でのジンバルの罠: 肩のオイラー角の中央の角度が 90°、手を失われた軸まわりに 40° 引く",
);
pub const IK_SKELETON_CLIP: Text = Text::new("this clip's skeleton", "このクリップのスケルトン");
pub const IK_EULER_RESIDUAL: Text = Text::new("Euler: residual", "オイラー角: 残差");
pub const IK_EULER_ITERATIONS: Text = Text::new("Euler: iterations", "オイラー角: 反復回数");
pub const IK_EXPMAP_RESIDUAL: Text = Text::new("expmap: residual", "expmap: 残差");
pub const IK_EXPMAP_ITERATIONS: Text = Text::new("expmap: iterations", "expmap: 反復回数");
pub const CONVERGED_BELOW: Text = Text::new("reached: residual at most", "到達: 残差の上限");
pub const IK_WHY_HOLDS: Text = Text::new(
    "Euler is left {euler} mm off (no Euler angle turns about the lost axis); expmap reaches {expmap} mm in {iterations} iterations.",
    "オイラー角は {euler} mm 残る（失われた軸まわりに回せる角度がない）。expmap は {iterations} 回で {expmap} mm に到達。",
);
pub const IK_WHY_NOT: Text = Text::new(
    "Euler ends {euler} mm off and expmap {expmap} mm off.",
    "オイラー角の残差は {euler} mm、expmap は {expmap} mm。",
);

// Blending sequences.
pub const SEQUENCE_CLAIM: Text = Text::new(
    "Blending animation sequences by their raw Euler channels breaks; quaternion + expmap does not.",
    "アニメーションシーケンスを生のオイラー角チャンネルでブレンドすると破綻するが、クォータニオン＋expmap では破綻しない。",
);
pub const SEQUENCE_INPUT: Text = Text::new(
    "the blend-space demo's turning pair (walks turning 90°/s and 150°/s, channels as a BVH converter stores them), equal weights, {samples} phases of the cycle",
    "ブレンドスペースデモの旋回ペア（毎秒 90° と 150° で旋回する歩行、BVH 変換器が保存する形のチャンネル）、等しい重み、1 周期の {samples} 位相",
);
pub const NAIVE_EULER_MAX: Text = Text::new(
    "raw Euler channels: worst joint vs Karcher",
    "生のオイラー角チャンネル: カルチャー平均との最大差",
);
pub const LOG_SPACE_MAX: Text = Text::new(
    "quaternion + expmap: worst joint vs Karcher",
    "クォータニオン＋expmap: カルチャー平均との最大差",
);
pub const NLERP_MAX: Text = Text::new(
    "normalised quaternion sum: worst joint vs Karcher",
    "クォータニオン和の正規化: カルチャー平均との最大差",
);
pub const BREAKS_ABOVE: Text = Text::new("breaks: worst joint above", "破綻: 最大差がこれを超える");
pub const SOUND_BELOW: Text = Text::new("sound: worst joint below", "健全: 最大差がこれ未満");
pub const SEQUENCE_WHY_HOLDS: Text = Text::new(
    "The stored root channels are ~180° apart on two axes while the rotations are not: raw Euler is {naive}° off, quaternion + expmap {log}°.",
    "保存されたルートのチャンネルは二つの軸で約 180° 離れているが回転は近い。生のオイラー角は {naive}° ずれ、クォータニオン＋expmap は {log}°。",
);
pub const SEQUENCE_WHY_NOT: Text = Text::new(
    "Raw Euler is {naive}° off and quaternion + expmap {log}°.",
    "生のオイラー角は {naive}°、クォータニオン＋expmap は {log}° ずれる。",
);

// Smoothing.
pub const SMOOTHING_CLAIM: Text = Text::new(
    "Smoothing raw Euler channels produces wrap artefacts that the expmap filter avoids.",
    "生のオイラー角チャンネルを平滑化すると角度の折り返しによる破綻が生じるが、expmap のフィルタでは生じない。",
);
pub const SMOOTHING_INPUT: Text = Text::new(
    "this clip with the smoothing demo's settings: noise {noise}° (seed {seed}), Gaussian σ {sigma} frames; joint and End Site error against the clean clip",
    "平滑化デモの設定でこのクリップ: ノイズ {noise}°（シード {seed}）、ガウス σ {sigma} フレーム。元のクリップに対する関節と End Site の誤差",
);
pub const RAW_EULER_MAX: Text = Text::new(
    "raw Euler filter: max error",
    "生のオイラー角のフィルタ: 最大誤差",
);
pub const RAW_EULER_RMS: Text = Text::new(
    "raw Euler filter: RMS error",
    "生のオイラー角のフィルタ: RMS 誤差",
);
pub const UNWRAPPED_EULER_MAX: Text = Text::new(
    "unwrapped Euler filter: max error",
    "連続化したオイラー角のフィルタ: 最大誤差",
);
pub const EXPMAP_FILTER_MAX: Text = Text::new(
    "expmap filter (Lee–Shin): max error",
    "expmap のフィルタ（Lee–Shin）: 最大誤差",
);
pub const EXPMAP_FILTER_RMS: Text = Text::new(
    "expmap filter (Lee–Shin): RMS error",
    "expmap のフィルタ（Lee–Shin）: RMS 誤差",
);
pub const ARTEFACT_RATIO_ABOVE: Text = Text::new(
    "wrap artefacts: raw Euler RMS / expmap RMS at least",
    "折り返しの破綻: 生のオイラー角の RMS / expmap の RMS がこれ以上",
);
pub const SMOOTHING_WHY_HOLDS: Text = Text::new(
    "Raw Euler averages across the ±180° jumps: {raw} cm RMS error against expmap's {expmap} cm ({ratio}×).",
    "生のオイラー角は ±180° の跳びをまたいで平均してしまう。RMS 誤差 {raw} cm に対し expmap は {expmap} cm（{ratio} 倍）。",
);
pub const SMOOTHING_WHY_CONDITIONAL: Text = Text::new(
    "Only where the channels wrap: on this clip the raw Euler filter's RMS error is {raw} cm against expmap's {expmap} cm ({ratio}×), no artefact.",
    "チャンネルが折り返す場合に限る。このクリップでは生のオイラー角の RMS 誤差 {raw} cm、expmap は {expmap} cm（{ratio} 倍）で破綻はない。",
);

// PCA.
pub const PCA_CLAIM: Text = Text::new(
    "At equal numbers of principal components, PCA of expmap curves loses less than PCA of Euler curves.",
    "主成分分析 (PCA) では、同じ成分数なら expmap の曲線の方がオイラー角の曲線より誤差が小さい。",
);
pub const PCA_INPUT: Text = Text::new(
    "this clip, Euler curves in its channel order unwrapped over time; joint RMS error against the original, over k = 1 … {dims}; the demo's k = {k}",
    "このクリップ、オイラー角はファイルのチャンネル順で時間方向に連続化。元に対する関節の RMS 誤差、k = 1 … {dims}。デモの k = {k}",
);
pub const PCA_EULER_P99: Text = Text::new(
    "Euler at the demo's k: vertex p99 error",
    "デモの k でのオイラー角: 頂点誤差 p99",
);
pub const PCA_EXPMAP_P99: Text = Text::new(
    "expmap at the demo's k: vertex p99 error",
    "デモの k での expmap: 頂点誤差 p99",
);
pub const PCA_EULER_RMS: Text = Text::new(
    "Euler at the demo's k: joint RMS error",
    "デモの k でのオイラー角: 関節 RMS 誤差",
);
pub const PCA_EXPMAP_RMS: Text = Text::new(
    "expmap at the demo's k: joint RMS error",
    "デモの k での expmap: 関節 RMS 誤差",
);
pub const PCA_EXPMAP_WINS: Text = Text::new(
    "values of k where expmap loses less",
    "expmap の方が誤差が小さい k の数",
);
pub const PCA_EULER_WINS: Text = Text::new(
    "values of k where Euler loses less",
    "オイラー角の方が誤差が小さい k の数",
);
pub const COMPARED_ABOVE: Text = Text::new(
    "compared where either error is above",
    "どちらかの誤差がこれを超える k だけ比較",
);
pub const PCA_SWEEP_X: Text = Text::new("principal components k", "主成分の数 k");
pub const PCA_SWEEP_EULER: Text = Text::new("Euler (unwrapped)", "オイラー角（連続化）");
pub const PCA_SWEEP_EXPMAP: Text = Text::new("expmap", "expmap");
pub const PCA_SWEEP_QUAT: Text = Text::new("quaternion components", "クォータニオン成分");
pub const PCA_WHY_HOLDS: Text = Text::new(
    "Expmap loses less at every k compared ({wins} values).",
    "比較したすべての k（{wins} 通り）で expmap の方が誤差が小さい。",
);
pub const PCA_WHY_CONDITIONAL: Text = Text::new(
    "Depends on k: Euler loses less at k = {euler_ks}, expmap at the other {wins}.",
    "k による。k = {euler_ks} ではオイラー角の方が、残り {wins} 通りでは expmap の方が誤差が小さい。",
);
pub const PCA_WHY_NOT: Text = Text::new(
    "Euler loses less at every k compared ({wins} values).",
    "比較したすべての k（{wins} 通り）でオイラー角の方が誤差が小さい。",
);

// Rigid body.
pub const RIGID_CLAIM: Text = Text::new(
    "A quaternion pose advanced by exp of the angular velocity keeps the rigid body's world angular momentum, where integrating Euler-angle rates drifts near ±90° pitch.",
    "クォータニオンの姿勢を角速度の exp で進めれば剛体の世界座標系での角運動量が保たれるが、オイラー角の変化率を積分すると ±90° のピッチ付近でずれる。",
);
pub const RIGID_INPUT: Text = Text::new(
    "the rigid-body demo's T-handle in its gimbal-lock spin (pitch passes ±90° twice a turn), {secs} s at 1/120 s steps; quaternion + expmap by Lie splitting",
    "剛体デモの T 字ハンドル、ジンバルロックのスピン（1 回転に 2 回ピッチが ±90° を通る）、1/120 秒刻みで {secs} 秒。クォータニオン＋expmap は Lie 分割",
);
pub const LIE_L_DRIFT: Text = Text::new(
    "quaternion + expmap (Lie splitting): largest turn of world L",
    "クォータニオン＋expmap（Lie 分割）: 世界座標の L の最大の向きのずれ",
);
pub const EXPLICIT_L_DRIFT: Text = Text::new(
    "quaternion + expmap (explicit Euler ω): largest turn of world L",
    "クォータニオン＋expmap（陽的オイラー法の ω）: 世界座標の L の最大の向きのずれ",
);
pub const EULER_RATES_L_DRIFT: Text = Text::new(
    "Euler-angle rates: largest turn of world L",
    "オイラー角の変化率: 世界座標の L の最大の向きのずれ",
);
pub const LIE_ORIENTATION_ERROR: Text = Text::new(
    "quaternion + expmap (Lie splitting): orientation error at the end",
    "クォータニオン＋expmap（Lie 分割）: 終了時の姿勢誤差",
);
pub const EULER_RATES_ORIENTATION_ERROR: Text = Text::new(
    "Euler-angle rates: orientation error at the end",
    "オイラー角の変化率: 終了時の姿勢誤差",
);
pub const KEPT_BELOW: Text = Text::new("kept: L turns at most", "保存: L の向きのずれの上限");
pub const DRIFTS_ABOVE: Text = Text::new(
    "drifts: L turns more than",
    "ずれ: L の向きのずれがこれを超える",
);
pub const RIGID_WHY_HOLDS: Text = Text::new(
    "World L turns by {lie}° with quaternion + expmap and by {rates}° with Euler-angle rates, which divide by cos(pitch).",
    "世界座標の L の向きは、クォータニオン＋expmap では {lie}°、cos(ピッチ) で割るオイラー角の変化率では {rates}° ずれる。",
);
pub const RIGID_WHY_CONDITIONAL: Text = Text::new(
    "Holds with a momentum-conserving update of ω (Lie splitting: {lie}°); the same exp step with explicit Euler for ω turns L by {explicit}°. Euler-angle rates: {rates}°.",
    "ω を角運動量を保つ方法で更新すれば成り立つ（Lie 分割: {lie}°）。同じ exp の更新でも ω を陽的オイラー法で進めると L は {explicit}° ずれる。オイラー角の変化率: {rates}°。",
);
pub const RIGID_WHY_NOT: Text = Text::new(
    "World L turns by {lie}° with quaternion + expmap and by {rates}° with Euler-angle rates.",
    "世界座標の L の向きは、クォータニオン＋expmap で {lie}°、オイラー角の変化率で {rates}° ずれる。",
);
pub const NOT_MEASURED: Text = Text::new(
    "Not measured here: {error}.",
    "ここでは測定できない: {error}。",
);
pub const VEC_QUAT_SPEEDUP: Text = Text::new(
    "vector3 + quaternion: speed-up over the matrix",
    "ベクトル3＋クォータニオン: 行列に対する速度比",
);
