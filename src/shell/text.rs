//! The shell's strings (crate::text): the demo list, status line, help overlay, banners.

crate::text::table! {
    /// The shell's strings.
    pub TEXT: Strings {
        app_title: "kaiten 回転: mastering 3D rotations", "kaiten 回転: 3次元回転を極める";
        app_name: "kaiten 回転", "kaiten 回転";
        curves: "curves: {representation} (E)", "カーブ: {representation} (E)";
        fps_not_measured: "fps: not measured yet", "fps: 計測中";
        help_hint: "F1: keys", "F1: キー一覧";
        help_title: "Keys", "キー一覧";
        view_hidden: "3D view hidden: V reveals it", "3D ビューは隠れています: V で表示";
        could_not_open: "Could not open: {message}", "開けませんでした: {message}";
        dismiss: "dismiss", "閉じる";
        open_button: "Open… (Ctrl+O)", "開く… (Ctrl+O)";
        recent: "Recent files", "最近のファイル";
        dialog_title: "Open a motion (.bvh, .amc) or a mesh (.obj)", "モーション (.bvh, .amc) またはメッシュ (.obj) を開く";
        dialog_asf_title: "The skeleton (.asf) of {amc}", "{amc} のスケルトン (.asf)";
        dialog_open: "Open", "開く";
        dialog_cancel: "Cancel", "キャンセル";
        dialog_file: "File:", "ファイル:";
        dialog_hidden: "Show hidden", "隠しファイルを表示";
        dialog_parent: "Parent folder", "親フォルダ";
        dialog_refresh: "Refresh", "更新";
        stage_on: "stage", "ステージ";
        language: "language: {name} (F2)", "言語: {name} (F2)";
        key_prev_next: "previous / next screen (stops at the ends)", "前 / 次の画面 (端で止まる)";
        key_first_last: "first / last screen", "最初 / 最後の画面";
        name_first_last: "Home / End", "Home / End";
        key_overview: "overview of every screen (arrows, Enter)", "全画面の一覧 (矢印、Enter)";
        name_overview: "Esc", "Esc";
        key_blackout: "blackout: blank the screen, and back", "ブラックアウト: 画面を消す / 戻す";
        key_reset: "reset the demo to its opening state", "デモを初期状態に戻す";
        name_reset: "Backspace", "Backspace";
        card_hint: "any key or {secs} s", "任意のキーまたは {secs} 秒";
        saved: "saved {path}", "保存しました: {path}";
        save_failed: "could not save: {message}", "保存できませんでした: {message}";
        readback_failed: "reading the frame back from the GPU failed", "GPU からのフレームの読み戻しに失敗しました";
        overview_title: "Overview: arrows choose, Enter opens, Esc closes", "一覧: 矢印で選択、Enter で開く、Esc で閉じる";
        key_jump: "jump to demo 1 - 9", "デモ 1 - 9 へ移動";
        key_play: "play / pause", "再生 / 一時停止";
        key_curves: "curves: Euler, expmap, both", "カーブ: オイラー角、expmap、両方";
        key_hide: "hide panels (clean 3D view)", "パネルを隠す (3D ビューのみ)";
        key_frame: "frame the subject", "被写体に合わせる";
        key_fullscreen: "fullscreen", "全画面";
        key_status: "status line (frame rate, GPU) in stage mode", "ステージモードでのステータス行 (フレームレート、GPU)";
        key_language: "language: 日本語 / English", "言語: 日本語 / English";
        key_stage: "stage mode (large text for a hall)", "ステージモード (会場向けの大きな文字)";
        key_claims: "the claims, checked", "講演の主張の検証";
        key_autoplay: "play the demo by itself (any key or the mouse takes over)", "デモの自動実演 (他のキーやマウスで手動に戻る)";
        key_scale: "UI scale", "UI の拡大縮小";
        key_save: "save a PNG of the window", "ウィンドウを PNG で保存";
        key_cancel: "cancel the computation in progress (what is shown stays)", "実行中の計算を中止 (表示中の結果は残る)";
        key_help: "this help", "このヘルプ";
        name_prev_next: "Left Right / PageUp PageDown", "← → / PageUp PageDown";
        name_jump: "1 - 9", "1 - 9";
        name_scale: "Ctrl+= / Ctrl+-", "Ctrl+= / Ctrl+-";
        name_help: "F1 or ?", "F1 または ?";
        name_mouse: "mouse", "マウス";
        key_mouse: "left-drag orbit, wheel zoom, right/middle-drag pan, click picks a joint",
            "左ドラッグで回転、ホイールでズーム、右/中ドラッグで移動、クリックで関節を選択";
    }
}
