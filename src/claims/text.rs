//! Every word the claim rows and the `claims` screen show, in the string table
//! ([`crate::text`]): English and Japanese side by side, `{name}` marking a value filled in.

crate::text::table! {
    /// The strings of `kaiten claims` and the `claims` screen.
    pub TEXT: Strings {
        claim: "Every claim of the talk, checked on this clip: it holds, holds with a condition, or does not.",
            "講演の主張をこのクリップですべて検証: 成り立つ、条件付きで成り立つ、成り立たない。";
        speaker_notes: "Point at the three counts, then at any row that is conditional and say its condition. Open another clip and the verdicts are recomputed.",
            "3 つの件数を示し、条件付きの行を示してその条件を述べる。別のクリップを開くと判定が再計算される。";
        holds: "holds",
            "成り立つ";
        conditional: "conditional",
            "条件付き";
        does_not_hold: "does not hold",
            "成り立たない";
        screen_title: "Claims, checked",
            "講演の主張を検証する";
        screen_intro: "Every claim of the talk measured on the clip on show (drop a .bvh or .amc to change it), with the thresholds each verdict is read against.",
            "講演の各主張を表示中のクリップで測定し、判定に使ったしきい値とともに示します（.bvh / .amc をドロップで切り替え）。";
        screen_running: "measuring",
            "測定中";
        key_rows: "previous / next claim",
            "前 / 次の主張";
        column_verdict: "verdict",
            "判定";
        thresholds: "thresholds",
            "しきい値";
        builtin_skeleton: "the built-in skeleton (this one has no LeftArm and LeftHand)",
            "内蔵スケルトン（このスケルトンには LeftArm と LeftHand がない）";
        composition_claim: "Composing rotation matrices or quaternions depends on the order; composing by expmap addition does not.",
            "回転行列やクォータニオンの合成は順序に依存するが、指数写像 (expmap) の加算による合成は順序に依存しない。";
        composition_input: "the composition demo's pair: 75° about X and 75° about Y",
            "合成デモの組: X 軸まわり 75° と Y 軸まわり 75°";
        matrix_order_gap: "matrices: R0·R1 vs R1·R0",
            "回転行列: R0·R1 と R1·R0 の差";
        quat_order_gap: "quaternions: q0·q1 vs q1·q0",
            "クォータニオン: q0·q1 と q1·q0 の差";
        sum_order_gap: "expmap sum: exp(log q0 + log q1) vs exp(log q1 + log q0)",
            "expmap の和: 順序を入れ替えた差";
        order_matters_above: "order matters above",
            "これを超えると順序依存";
        order_free_below: "order-free at or below",
            "これ以下なら順序に依存しない";
        composition_why_holds: "The two products differ by {gap}°; the sum is the same either way (a sum of vectors commutes).",
            "二つの積は {gap}° 異なるが、和はどちらの順でも同じ（ベクトルの和は可換）。";
        composition_why_not: "The products differ by {gap}° and the sums by {sum_gap}°.",
            "積の差は {gap}°、和の差は {sum_gap}°。";
        expmap_add_claim: "Expmap addition approximates composition, q0·q1 ≈ exp(log q0 + log q1): the error grows with the angles and vanishes at 0.",
            "指数写像の加算 exp(log q0 + log q1) は合成 q0·q1 の近似で、誤差は角度とともに増え、0 で消える。";
        expmap_add_input: "the composition demo's axes (X and Y), both angles swept together from 0° to 180°",
            "合成デモの軸（X と Y）、両方の角度を 0° から 180° まで同時に変化";
        add_error_at_0: "error at 0°",
            "0° での誤差";
        add_error_at_1: "error at 1°",
            "1° での誤差";
        add_error_at_75: "error at 75° (the demo's pair)",
            "75° での誤差（デモの組）";
        add_error_exponent: "growth exponent near 0 (log2 of error(2°)/error(1°))",
            "0 付近の増加の次数（log2 誤差(2°)/誤差(1°)）";
        add_grows_up_to: "grows monotonically up to",
            "単調に増加する範囲の上限";
        vanishes_below: "vanishes: error at 0° at most",
            "消える: 0° での誤差の上限";
        add_sweep_x: "angle of each rotation",
            "各回転の角度";
        add_sweep_error: "sum vs q0·q1",
            "和と q0·q1 の差";
        expmap_add_why_holds: "0 at 0°, then second order (exponent {exponent}): {at75}° at the demo's 75° and growing all the way to 180°.",
            "0° で 0、その後は二次（次数 {exponent}）で増え、デモの 75° で {at75}°、180° まで増え続ける。";
        expmap_add_why_conditional: "0 at 0° and second order near it (exponent {exponent}), but it grows only up to {up_to}°: past that the error falls again.",
            "0° で 0、付近では二次（次数 {exponent}）だが、増えるのは {up_to}° まで。それ以降は誤差が再び減る。";
        expmap_add_why_not: "The error at 0° is {at0}°: it does not vanish.",
            "0° での誤差が {at0}° で、消えない。";
        interpolation_input: "the interpolation demo's keys: XYZ (−30°, 40°, 10°) to (140°, 0°, −140°)",
            "補間デモのキー: XYZ (−30°, 40°, 10°) から (140°, 0°, −140°)";
        slerp_claim: "Only SLERP interpolates two orientations at constant angular speed.",
            "二つの姿勢を一定の角速度で補間するのは SLERP だけである。";
        speed_spread_slerp: "slerp: speed spread (max − min) / mean",
            "slerp: 角速度のばらつき（最大 − 最小）/ 平均";
        speed_spread_nlerp: "nlerp: speed spread",
            "nlerp: 角速度のばらつき";
        speed_spread_euler: "linear Euler: speed spread",
            "オイラー角の線形補間: 角速度のばらつき";
        speed_spread_expmap: "linear expmap: speed spread",
            "expmap の線形補間: 角速度のばらつき";
        constant_speed_below: "constant speed: spread at most",
            "一定速度: ばらつきの上限";
        slerp_why_holds: "Slerp's speed is flat; the others vary by {least}% or more along the way.",
            "slerp の角速度は一定で、他の方法は途中で {least}% 以上変化する。";
        slerp_why_not: "Slerp's spread is {slerp}% and the least of the others' {least}%.",
            "slerp のばらつきは {slerp}%、他の方法の最小は {least}%。";
        euler_arc_claim: "Linear interpolation of Euler angles leaves the great arc between the two orientations.",
            "オイラー角の線形補間は、二つの姿勢を結ぶ大円弧から外れる。";
        euler_arc_input: "the interpolation demo's keys, and every joint of this clip with keys {key_secs} s apart",
            "補間デモのキーと、このクリップの全関節（キー間隔 {key_secs} 秒）";
        euler_off_arc: "linear Euler: off the arc (demo keys)",
            "オイラー角の線形補間: 大円弧からのずれ（デモのキー）";
        expmap_off_arc: "linear expmap: off the arc (demo keys)",
            "expmap の線形補間: 大円弧からのずれ（デモのキー）";
        nlerp_off_arc: "nlerp: off the arc (demo keys)",
            "nlerp: 大円弧からのずれ（デモのキー）";
        clip_euler_off_arc: "linear Euler on this clip: largest distance from the arc",
            "このクリップでのオイラー角の線形補間: 大円弧からの最大のずれ";
        leaves_arc_above: "leaves the arc above",
            "これを超えると大円弧から外れる";
        euler_arc_why_holds: "{demo}° off on the demo's keys and up to {clip}° on this clip's; slerp and nlerp stay on the arc.",
            "デモのキーで {demo}°、このクリップで最大 {clip}° 外れる。slerp と nlerp は大円弧上にある。";
        euler_arc_why_conditional: "{demo}° off on the demo's keys, but only {clip}° on this clip's: keys this close are nearly on the arc anyway.",
            "デモのキーでは {demo}° 外れるが、このクリップでは {clip}° だけ。キーが近ければほぼ大円弧上にある。";
        euler_arc_why_not: "Only {demo}° off on the demo's keys.",
            "デモのキーでのずれは {demo}° だけ。";
        blend_matrix_claim: "The quaternion + expmap blend q1·exp(Σ a_i log(q1⁻¹·q_i)) is more accurate than the weighted sum of rotation matrices, normalised.",
            "クォータニオン＋expmap によるブレンド q1·exp(Σ a_i log(q1⁻¹·q_i)) は、回転行列の重み付き和の正規化より正確である。";
        blend_quat_claim: "The quaternion + expmap blend q1·exp(Σ a_i log(q1⁻¹·q_i)) is more accurate than the weighted sum of quaternions, normalised.",
            "クォータニオン＋expmap によるブレンドは、クォータニオンの重み付き和の正規化より正確である。";
        blend_expmap_claim: "The quaternion + expmap blend q1·exp(Σ a_i log(q1⁻¹·q_i)) is more accurate than the weighted sum of expmaps taken about the identity.",
            "クォータニオン＋expmap によるブレンドは、単位元まわりの expmap の重み付き和より正確である。";
        blend_input: "the averaging demo's presets, and every joint of this clip blending its rotations at frames {frames} (equal weights); error = angle from the Karcher mean",
            "平均化デモのプリセットと、このクリップの全関節でフレーム {frames} の回転をブレンド（等しい重み）。誤差はカルチャー平均からの角度";
        talk_central: "talk's blend: key-1-central preset (the demo's opening)",
            "講演のブレンド: キー 1 が中心の例（デモの最初の状態）";
        rough_central: "rough blend: key-1-central preset (the demo's opening)",
            "簡易ブレンド: キー 1 が中心の例（デモの最初の状態）";
        talk_spread: "talk's blend: widely spread preset",
            "講演のブレンド: 広く散らばったプリセット";
        rough_spread: "rough blend: widely spread preset",
            "簡易ブレンド: 広く散らばったプリセット";
        talk_moderate: "talk's blend: moderate preset",
            "講演のブレンド: 中程度のプリセット";
        rough_moderate: "rough blend: moderate preset",
            "簡易ブレンド: 中程度のプリセット";
        talk_clip_max: "talk's blend: worst joint of this clip",
            "講演のブレンド: このクリップで最悪の関節";
        rough_clip_max: "rough blend: worst joint of this clip",
            "簡易ブレンド: このクリップで最悪の関節";
        rough_wins_joints: "joints of this clip where the rough blend is closer",
            "このクリップで簡易ブレンドの方が近い関節の数";
        talk_wins_joints: "joints of this clip where the talk's blend is closer",
            "このクリップで講演のブレンドの方が近い関節の数";
        tie_below: "a tie: errors within",
            "引き分け: 誤差の差がこれ以内";
        blend_sweep_x: "spread of the widely spread preset (largest angle from key 1)",
            "広く散らばったプリセットの広がり（キー 1 からの最大角度）";
        blend_sweep_talk: "talk's blend vs Karcher",
            "講演のブレンドとカルチャー平均の差";
        blend_sweep_rough: "rough blend vs Karcher",
            "簡易ブレンドとカルチャー平均の差";
        blend_why_holds: "Never farther from the Karcher mean than the rough blend: closer on {presets} of 4 presets{note} and on {talk_wins} of this clip's moving joints.",
            "簡易ブレンドよりカルチャー平均から遠くなることはない。4 つのプリセットのうち {presets} つ{note}、このクリップの動く関節のうち {talk_wins} 関節でより近い。";
        blend_why_conditional: "Closer on {talk_wins} of this clip's moving joints and {presets} of 4 presets; the rough blend is closer {where}{crossover}.",
            "このクリップの動く関節のうち {talk_wins} 関節と 4 つのプリセットのうち {presets} つで講演のブレンドが近い。簡易ブレンドの方が近いのは: {where}{crossover}。";
        blend_why_not: "Never closer here: {where}.",
            "ここでは一度も近くならない: {where}。";
        blend_where_central: "key-1-central",
            "キー 1 が中心の";
        blend_where_spread: "widely spread",
            "広く散らばった";
        blend_where_moderate: "moderate",
            "中程度の";
        blend_where_close: "close",
            "近い";
        blend_where_preset: "on the {names} preset",
            "{names}プリセット";
        blend_where_presets: "on the {names} presets",
            "{names}プリセット";
        blend_where_joints: "on {n} of this clip's joints",
            "このクリップの {n} 関節";
        blend_where_equal: " (their key 1 is the identity, where the two forms are the same)",
            "（キー 1 が単位元で、そこでは二つの式は一致する）";
        blend_crossover: " (on the preset, past a spread of {angle}°)",
            "（プリセットでは広がり {angle}° 以上）";
        gimbal_claim: "Euler angles lose a degree of freedom at gimbal lock; expmap does not.",
            "オイラー角はジンバルロックで自由度を一つ失うが、expmap は失わない。";
        gimbal_input: "every one of the 24 conventions at its lock (middle angle ±90°, or 0° for proper orders), and every joint-frame of this clip in its own channel order",
            "24 通りの規約それぞれのロック点（中央の角度 ±90°、対称な順序では 0°）と、このクリップの全関節・全フレーム（ファイルのチャンネル順）";
        gimbal_outer_axes: "Euler at lock: angle between the first and third turning axes (largest over conventions)",
            "ロック時のオイラー角: 第 1 と第 3 の回転軸のなす角（全規約で最大）";
        gimbal_expmap_sigma: "expmap at the same rotations: smallest singular value of the map to angular velocity",
            "同じ回転での expmap: 角速度への写像の最小特異値";
        gimbal_clip_closest: "this clip: closest approach to lock (first/third axes apart)",
            "このクリップ: ロックへの最接近（第 1・第 3 軸のなす角）";
        gimbal_clip_near: "this clip: joint-frames near lock",
            "このクリップ: ロック付近の関節・フレームの割合";
        locked_below: "a degree of freedom lost: axes apart at most",
            "自由度の喪失: 軸のなす角の上限";
        full_rank_above: "no loss: smallest singular value at least",
            "喪失なし: 最小特異値の下限";
        near_lock_below: "near lock: axes apart below",
            "ロック付近: 軸のなす角がこれ未満";
        gimbal_why_holds: "At lock the first and third axes coincide (rank 2) while expmap keeps full rank (σ ≥ {sigma}); this clip comes within {closest}° of lock in its own channel order.",
            "ロック時には第 1 軸と第 3 軸が一致して階数 2 になるが、expmap は最大階数を保つ（σ ≥ {sigma}）。このクリップはファイルのチャンネル順でロックまで {closest}° に近づく。";
        gimbal_why_not: "At lock the axes are {axes}° apart and expmap's smallest singular value is {sigma}.",
            "ロック時の軸のなす角は {axes}°、expmap の最小特異値は {sigma}。";
        fk_bytes_claim: "A joint pose as vector3 + quaternion (7 floats) is smaller than a 4×4 matrix (16 floats).",
            "関節の姿勢はベクトル3＋クォータニオン（7 要素）の方が 4×4 行列（16 要素）より小さい。";
        fk_input: "this clip's skeleton ({joints} joints)",
            "このクリップのスケルトン（{joints} 関節）";
        mat4_bytes: "4×4 matrix: bytes per pose",
            "4×4 行列: 1 ポーズのバイト数";
        vec_quat_bytes: "vector3 + quaternion: bytes per pose",
            "ベクトル3＋クォータニオン: 1 ポーズのバイト数";
        soa_bytes: "vector3 + quaternion, SoA: bytes per pose",
            "ベクトル3＋クォータニオン（SoA）: 1 ポーズのバイト数";
        smaller_below: "smaller: vector3 + quaternion / matrix below",
            "小さい: ベクトル3＋クォータニオン / 行列がこれ未満";
        fk_bytes_why_holds: "{vq} vs {mat4} bytes per pose: 7 floats padded to 8 by glam's aligned quaternion, against 16.",
            "1 ポーズ {vq} バイト対 {mat4} バイト。7 要素は glam のアラインされたクォータニオンで 8 に詰められ、行列は 16。";
        fk_bytes_why_not: "{vq} vs {mat4} bytes per pose.",
            "1 ポーズ {vq} バイト対 {mat4} バイト。";
        fk_speed_claim: "Forward kinematics is faster with vector3 + quaternion poses than with 4×4 matrices.",
            "順運動学 (FK) はベクトル3＋クォータニオンの方が 4×4 行列より速い。";
        fk_speed_input: "this clip, {frames} frames per pass, medians of {samples} interleaved samples ({profile} build)",
            "このクリップ、1 回 {frames} フレーム、交互に計測した {samples} 回の中央値（{profile} ビルド）";
        mat4_us: "4×4 matrix: µs per pass",
            "4×4 行列: 1 回あたりの µs";
        vec_quat_us: "vector3 + quaternion: µs per pass",
            "ベクトル3＋クォータニオン: 1 回あたりの µs";
        soa_us: "vector3 + quaternion, SoA: µs per pass",
            "ベクトル3＋クォータニオン（SoA）: 1 回あたりの µs";
        faster_above: "faster: matrix time / vector3 + quaternion time above",
            "速い: 行列の時間 / ベクトル3＋クォータニオンの時間がこれを超える";
        fk_speed_why_holds: "{speedup}× the matrix speed here (SoA {soa}×); a timing of this machine and build.",
            "ここでは行列の {speedup} 倍の速さ（SoA は {soa} 倍）。このマシンとビルドでの計測値。";
        fk_speed_why_not: "Only {speedup}× the matrix speed here: the quaternion chain costs more arithmetic; laid out SoA it is {soa}×. A timing of this machine and build.",
            "ここでは行列の {speedup} 倍にとどまる。クォータニオンの連鎖は演算が多い。SoA 配置なら {soa} 倍。このマシンとビルドでの計測値。";
        fk_speed_why_untimed: "Not timed in this run (deterministic mode); the speed depends on the machine, the build and the memory layout.",
            "この実行では計測していない（決定的モード）。速度はマシン、ビルド、メモリ配置に依存する。";
        fk_speed_why_debug: "Timed in a debug build, which says nothing about speed: run a release build.",
            "デバッグビルドで計測したため速度の判断はできない。リリースビルドで実行すること。";
        ik_claim: "Jacobian IK parameterised by Euler angles stalls in the gimbal trap, where expmap converges.",
            "オイラー角で表したヤコビアン IK はジンバルの罠で止まるが、expmap では収束する。";
        ik_input: "the gimbal trap on {skeleton}: shoulder at Euler middle angle 90°, hand pulled 40° about the lost axis",
            "{skeleton} でのジンバルの罠: 肩のオイラー角の中央の角度が 90°、手を失われた軸まわりに 40° 引く";
        ik_skeleton_clip: "this clip's skeleton",
            "このクリップのスケルトン";
        ik_euler_residual: "Euler: residual",
            "オイラー角: 残差";
        ik_euler_iterations: "Euler: iterations",
            "オイラー角: 反復回数";
        ik_expmap_residual: "expmap: residual",
            "expmap: 残差";
        ik_expmap_iterations: "expmap: iterations",
            "expmap: 反復回数";
        converged_below: "reached: residual at most",
            "到達: 残差の上限";
        ik_why_holds: "Euler is left {euler} mm off (no Euler angle turns about the lost axis); expmap reaches {expmap} mm in {iterations} iterations.",
            "オイラー角は {euler} mm 残る（失われた軸まわりに回せる角度がない）。expmap は {iterations} 回で {expmap} mm に到達。";
        ik_why_not: "Euler ends {euler} mm off and expmap {expmap} mm off.",
            "オイラー角の残差は {euler} mm、expmap は {expmap} mm。";
        sequence_claim: "Blending animation sequences by their raw Euler channels breaks; quaternion + expmap does not.",
            "アニメーションシーケンスを生のオイラー角チャンネルでブレンドすると破綻するが、クォータニオン＋expmap では破綻しない。";
        sequence_input: "the blend-space demo's turning pair (walks turning 90°/s and 150°/s, channels as a BVH converter stores them), equal weights, {samples} phases of the cycle",
            "ブレンドスペースデモの旋回ペア（毎秒 90° と 150° で旋回する歩行、BVH 変換器が保存する形のチャンネル）、等しい重み、1 周期の {samples} 位相";
        naive_euler_max: "raw Euler channels: worst joint vs Karcher",
            "生のオイラー角チャンネル: カルチャー平均との最大差";
        log_space_max: "quaternion + expmap: worst joint vs Karcher",
            "クォータニオン＋expmap: カルチャー平均との最大差";
        nlerp_max: "normalised quaternion sum: worst joint vs Karcher",
            "クォータニオン和の正規化: カルチャー平均との最大差";
        breaks_above: "breaks: worst joint above",
            "破綻: 最大差がこれを超える";
        sound_below: "sound: worst joint below",
            "健全: 最大差がこれ未満";
        sequence_why_holds: "The stored root channels are ~180° apart on two axes while the rotations are not: raw Euler is {naive}° off, quaternion + expmap {log}°.",
            "保存されたルートのチャンネルは二つの軸で約 180° 離れているが回転は近い。生のオイラー角は {naive}° ずれ、クォータニオン＋expmap は {log}°。";
        sequence_why_not: "Raw Euler is {naive}° off and quaternion + expmap {log}°.",
            "生のオイラー角は {naive}°、クォータニオン＋expmap は {log}° ずれる。";
        smoothing_claim: "Smoothing raw Euler channels produces wrap artefacts that the expmap filter avoids.",
            "生のオイラー角チャンネルを平滑化すると角度の折り返しによる破綻が生じるが、expmap のフィルタでは生じない。";
        smoothing_input: "this clip with the smoothing demo's settings: noise {noise}° (seed {seed}), Gaussian σ {sigma} frames; joint and End Site error against the clean clip",
            "平滑化デモの設定でこのクリップ: ノイズ {noise}°（シード {seed}）、ガウス σ {sigma} フレーム。元のクリップに対する関節と End Site の誤差";
        raw_euler_max: "raw Euler filter: max error",
            "生のオイラー角のフィルタ: 最大誤差";
        raw_euler_rms: "raw Euler filter: RMS error",
            "生のオイラー角のフィルタ: RMS 誤差";
        unwrapped_euler_max: "unwrapped Euler filter: max error",
            "アンラップしたオイラー角のフィルタ: 最大誤差";
        expmap_filter_max: "expmap filter (Lee–Shin): max error",
            "expmap のフィルタ（Lee–Shin）: 最大誤差";
        expmap_filter_rms: "expmap filter (Lee–Shin): RMS error",
            "expmap のフィルタ（Lee–Shin）: RMS 誤差";
        artefact_ratio_above: "wrap artefacts: raw Euler RMS / expmap RMS at least",
            "折り返しの破綻: 生のオイラー角の RMS / expmap の RMS がこれ以上";
        smoothing_why_holds: "Raw Euler averages across the ±180° jumps: {raw} cm RMS error against expmap's {expmap} cm ({ratio}×).",
            "生のオイラー角は ±180° の跳びをまたいで平均してしまう。RMS 誤差 {raw} cm に対し expmap は {expmap} cm（{ratio} 倍）。";
        smoothing_why_conditional: "Only where the channels wrap: on this clip the raw Euler filter's RMS error is {raw} cm against expmap's {expmap} cm ({ratio}×), no artefact.",
            "チャンネルが折り返す場合に限る。このクリップでは生のオイラー角の RMS 誤差 {raw} cm、expmap は {expmap} cm（{ratio} 倍）で破綻はない。";
        pca_claim: "At equal numbers of principal components, PCA of expmap curves loses less than PCA of Euler curves.",
            "主成分分析 (PCA) では、同じ成分数なら expmap の曲線の方がオイラー角の曲線より誤差が小さい。";
        pca_input: "this clip, Euler curves in its channel order, raw as files store them (each angle in ±180°) and unwrapped over time; joint RMS error against the original, over k = 1 … {dims}; the demo's k = {k}",
            "このクリップ。オイラー角はファイルのチャンネル順で、ファイルに格納されたままの生の値（各 ±180°）と、時間方向にアンラップした値。元に対する関節の RMS 誤差、k = 1 … {dims}。デモの k = {k}";
        pca_euler_p99: "raw Euler at the demo's k: vertex p99 error",
            "デモの k での生のオイラー角: 頂点誤差 p99";
        pca_unwrapped_p99: "unwrapped Euler at the demo's k: vertex p99 error",
            "デモの k でのアンラップしたオイラー角: 頂点誤差 p99";
        pca_expmap_p99: "expmap at the demo's k: vertex p99 error",
            "デモの k での expmap: 頂点誤差 p99";
        pca_euler_rms: "raw Euler at the demo's k: joint RMS error",
            "デモの k での生のオイラー角: 関節 RMS 誤差";
        pca_expmap_rms: "expmap at the demo's k: joint RMS error",
            "デモの k での expmap: 関節 RMS 誤差";
        pca_expmap_wins: "values of k where expmap loses less than raw Euler",
            "expmap の方が生のオイラー角より誤差が小さい k の数";
        pca_euler_wins: "values of k where raw Euler loses less",
            "生のオイラー角の方が誤差が小さい k の数";
        pca_unwrapped_wins: "values of k where unwrapped Euler loses less than expmap",
            "アンラップしたオイラー角の方が expmap より誤差が小さい k の数";
        pca_euler_jumps: "jumps of the raw Euler angles (over 180° in a frame)",
            "生のオイラー角の跳び（1 フレームで 180° 超）";
        compared_above: "compared where either error is above",
            "どちらかの誤差がこれを超える k だけ比較";
        pca_sweep_x: "principal components k",
            "主成分の数 k";
        pca_sweep_euler: "raw Euler",
            "生のオイラー角";
        pca_sweep_unwrapped: "unwrapped Euler",
            "アンラップしたオイラー角";
        pca_sweep_expmap: "expmap",
            "expmap";
        pca_sweep_quat: "quaternion components",
            "クォータニオン成分";
        pca_why_holds: "Expmap loses less than Euler at every k compared ({wins} values), raw or unwrapped.",
            "比較したすべての k（{wins} 通り）で、expmap の方がオイラー角（生でもアンラップしても）より誤差が小さい。";
        pca_why_unwrapped: "Holds against raw Euler at every k ({wins} values): its angles jump {jumps} times on this clip. Unwrapped Euler loses less at k = {unwrapped_ks}.",
            "生のオイラー角に対しては全 k（{wins} 通り）で成立。このクリップでは角度が {jumps} 回跳ぶ。アンラップしたオイラー角は k = {unwrapped_ks} で誤差が小さい。";
        pca_why_conditional: "Depends on k: raw Euler loses less at k = {raw_ks}, expmap at the other {wins}; its angles jump {jumps} times on this clip.",
            "k による。k = {raw_ks} では生のオイラー角の方が、残り {wins} 通りでは expmap の方が誤差が小さい。このクリップでは角度が {jumps} 回跳ぶ。";
        pca_why_conditional_smooth: "Depends on k: Euler loses less at k = {raw_ks}, expmap at the other {wins}; its angles never jump on this clip (raw and unwrapped are the same curves).",
            "k による。k = {raw_ks} ではオイラー角の方が、残り {wins} 通りでは expmap の方が誤差が小さい。このクリップでは角度が跳ばない（生とアンラップは同じ曲線）。";
        pca_why_not: "Raw Euler loses less at every k compared; its angles jump {jumps} times on this clip.",
            "比較したすべての k で生のオイラー角の方が誤差が小さい。このクリップでは角度が {jumps} 回跳ぶ。";
        pca_why_not_smooth: "Euler loses less at every k compared; its angles never jump on this clip (raw and unwrapped are the same curves).",
            "比較したすべての k でオイラー角の方が誤差が小さい。このクリップでは角度が跳ばない（生とアンラップは同じ曲線）。";
        codec_claim: "At equal error, expmap compresses better than Euler angles and quaternions.",
            "同じ誤差なら、expmap の方がオイラー角やクォータニオンよりよく圧縮できる。";
        codec_input: "this clip encoded by kaiten's codec (an engine codec of ACL's kind) in each space at {cm} cm asked, virtual vertices {vv} cm out (ACL's defaults); bytes of the whole stream, errors measured by FK of the decoded clip",
            "このクリップを kaiten のコーデック（ACL と同じ種類のエンジン用コーデック）で空間ごとに符号化。要求精度 {cm} cm、仮想頂点は {vv} cm 先（ACL の既定値）。バイト数はストリーム全体、誤差は復号したクリップの FK で測定";
        codec_expmap_bytes: "expmap: bytes",
            "expmap: バイト数";
        codec_quat_bytes: "quaternion (w dropped): bytes",
            "クォータニオン（w を省略）: バイト数";
        codec_euler_bytes: "Euler angles (unwrapped): bytes",
            "オイラー角（アンラップ）: バイト数";
        codec_euler_raw_bytes: "raw Euler angles (as stored): bytes",
            "生のオイラー角: バイト数";
        codec_expmap_max: "expmap: max vertex error",
            "expmap: 頂点誤差の最大";
        codec_quat_max: "quaternion (w dropped): max vertex error",
            "クォータニオン（w を省略）: 頂点誤差の最大";
        codec_euler_max: "Euler angles (unwrapped): max vertex error",
            "オイラー角（アンラップ）: 頂点誤差の最大";
        codec_euler_raw_max: "raw Euler angles (as stored): max vertex error",
            "生のオイラー角: 頂点誤差の最大";
        codec_lead: "expmap's lead: bytes fewer than the smallest other space",
            "expmap の差: ほかで最も小さい空間よりバイト数が少ない割合";
        codec_spread: "spread: the largest space over the smallest, minus 1",
            "ばらつき: 最大の空間と最小の空間の比 − 1";
        codec_even_within: "even: the lead within ±",
            "互角: 差がこの範囲内";
        codec_space_expmap: "expmap",
            "expmap";
        codec_space_quat: "quaternions",
            "クォータニオン";
        codec_space_euler: "unwrapped Euler angles",
            "アンラップしたオイラー角";
        codec_space_euler_raw: "raw Euler angles",
            "生のオイラー角";
        codec_why_holds: "Expmap takes {expmap} B, {lead} % fewer than the next space ({next}, {next_bytes} B), every space at {cm} cm asked.",
            "expmap は {expmap} B で、次に小さい空間（{next}、{next_bytes} B）より {lead} % 少ない。どの空間も要求精度 {cm} cm。";
        codec_why_ahead: "Only by {lead} %: expmap is the smallest ({expmap} B), but at {cm} cm the four spaces are within {spread} % of each other; with per-segment ranges the space barely matters.",
            "差はわずか {lead} %: expmap が最小（{expmap} B）だが、{cm} cm では 4 つの空間の差は {spread} % 以内。区間ごとの範囲縮小があると空間の違いはほとんど効かない。";
        codec_why_behind: "Within a few %: at {cm} cm the four spaces are within {spread} % of each other; {smallest} is the smallest ({smallest_bytes} B), expmap {behind} % larger; with per-segment ranges the space barely matters.",
            "差は数 % 以内: {cm} cm では 4 つの空間の差は {spread} % 以内。最小は{smallest}（{smallest_bytes} B）で、expmap は {behind} % 大きい。区間ごとの範囲縮小があると空間の違いはほとんど効かない。";
        codec_why_not: "{smallest} takes {smallest_bytes} B, {behind} % fewer than expmap's {expmap} B at {cm} cm asked.",
            "要求精度 {cm} cm で、{smallest}は {smallest_bytes} B と expmap の {expmap} B より {behind} % 少ない。";
        skin_claim: "Blending joint rotations as matrices loses volume; blending them as rotations keeps it.",
            "関節の回転を行列として混ぜると体積が失われ、回転として混ぜると保たれる。";
        skin_input: "the twist rig: a cylinder of radius 1 and length 4 ({vertices} vertices) on two joints, bone 1 twisted 0–180° and bent 90°; volume against the rest pose",
            "ツイストリグ: 半径 1、長さ 4 の円柱（頂点 {vertices} 個）を 2 つの関節で変形し、ボーン 1 を 0° から 180° までねじり、90° 曲げる。体積はレストポーズとの比";
        skin_lbs_volume_180: "matrix blend (LBS): volume at 180° of twist",
            "行列ブレンド（LBS）: 180° ねじったときの体積";
        skin_lbs_section_180: "matrix blend (LBS): smallest section at 180° of twist",
            "行列ブレンド（LBS）: 180° ねじったときの最小断面";
        skin_lbs_volume_bent: "matrix blend (LBS): volume bent 90°",
            "行列ブレンド（LBS）: 90° 曲げたときの体積";
        skin_dqs_change: "dual quaternions: largest volume change",
            "デュアルクォータニオン: 体積変化の最大";
        skin_qexp_change: "talk's blend (quaternion + expmap): largest volume change",
            "講演のブレンド（クォータニオン＋expmap）: 体積変化の最大";
        skin_alexa_change: "Alexa's log-matrix blend: largest volume change",
            "Alexa の行列対数ブレンド: 体積変化の最大";
        skin_loses_above: "the matrix blend loses volume: its loss at 180° above",
            "行列ブレンドが体積を失う: 180° での減少がこれを超える";
        skin_keeps_within: "a rotation blend keeps volume: its largest change at most",
            "回転のブレンドが体積を保つ: 最大の変化がこれ以下";
        skin_sweep_x: "twist of bone 1",
            "ボーン 1 のねじれ";
        skin_sweep_lbs: "matrix blend (LBS)",
            "行列ブレンド（LBS）";
        skin_sweep_dqs: "dual quaternions",
            "デュアルクォータニオン";
        skin_sweep_qexp: "talk's blend",
            "講演のブレンド";
        skin_sweep_alexa: "Alexa",
            "Alexa";
        skin_why_holds: "At 180° of twist the matrix blend keeps {lbs} % of the volume and its section shrinks to {section} % of the radius; dual quaternions and the talk's blend change the volume by at most {dqs} % and {qexp} %.",
            "180° ねじると行列ブレンドの体積は {lbs} % になり断面は半径の {section} % まで細るが、デュアルクォータニオンと講演のブレンドの体積変化は最大でも {dqs} % と {qexp} %。";
        skin_why_not: "Not here: the matrix blend keeps {lbs} % of the volume at 180°; dual quaternions and the talk's blend change it by up to {dqs} % and {qexp} %.",
            "ここでは成り立たない: 行列ブレンドの 180° での体積は {lbs} %、デュアルクォータニオンと講演のブレンドの変化は最大 {dqs} % と {qexp} %。";
        rigid_claim: "A quaternion pose advanced by exp of the angular velocity keeps the rigid body's world angular momentum, where integrating Euler-angle rates drifts near ±90° pitch.",
            "クォータニオンの姿勢を角速度の exp で進めれば剛体の世界座標系での角運動量が保たれるが、オイラー角の変化率を積分すると ±90° のピッチ付近でずれる。";
        rigid_input: "the rigid-body demo's T-handle in its gimbal-lock spin (pitch passes ±90° twice a turn), {secs} s at 1/120 s steps; quaternion + expmap by Lie splitting",
            "剛体デモの T 字ハンドル、ジンバルロックのスピン（1 回転に 2 回ピッチが ±90° を通る）、1/120 秒刻みで {secs} 秒。クォータニオン＋expmap は Lie 分割";
        lie_l_drift: "quaternion + expmap (Lie splitting): largest turn of world L",
            "クォータニオン＋expmap（Lie 分割）: 世界座標の L の最大の向きのずれ";
        explicit_l_drift: "quaternion + expmap (explicit Euler ω): largest turn of world L",
            "クォータニオン＋expmap（陽的オイラー法の ω）: 世界座標の L の最大の向きのずれ";
        euler_rates_l_drift: "Euler-angle rates: largest turn of world L",
            "オイラー角の変化率: 世界座標の L の最大の向きのずれ";
        lie_orientation_error: "quaternion + expmap (Lie splitting): orientation error at the end",
            "クォータニオン＋expmap（Lie 分割）: 終了時の姿勢誤差";
        euler_rates_orientation_error: "Euler-angle rates: orientation error at the end",
            "オイラー角の変化率: 終了時の姿勢誤差";
        kept_below: "kept: L turns at most",
            "保存: L の向きのずれの上限";
        drifts_above: "drifts: L turns more than",
            "ずれ: L の向きのずれがこれを超える";
        rigid_why_holds: "World L turns by {lie}° with quaternion + expmap and by {rates}° with Euler-angle rates, which divide by cos(pitch).",
            "世界座標の L の向きは、クォータニオン＋expmap では {lie}°、cos(ピッチ) で割るオイラー角の変化率では {rates}° ずれる。";
        rigid_why_conditional: "Holds with a momentum-conserving update of ω (Lie splitting: {lie}°); the same exp step with explicit Euler for ω turns L by {explicit}°. Euler-angle rates: {rates}°.",
            "ω を角運動量を保つ方法で更新すれば成り立つ（Lie 分割: {lie}°）。同じ exp の更新でも ω を陽的オイラー法で進めると L は {explicit}° ずれる。オイラー角の変化率: {rates}°。";
        rigid_why_not: "World L turns by {lie}° with quaternion + expmap and by {rates}° with Euler-angle rates.",
            "世界座標の L の向きは、クォータニオン＋expmap で {lie}°、オイラー角の変化率で {rates}° ずれる。";
        not_measured: "Not measured here: {error}.",
            "ここでは測定できない: {error}。";
        vec_quat_speedup: "vector3 + quaternion: speed-up over the matrix",
            "ベクトル3＋クォータニオン: 行列に対する速度比";
    }
}
