//! The readers' messages (crate::text): what a [`super::MocapError`] says, in both languages.
//! Most are "expected {what}, found {found}", the phrases filled in by the reader.

crate::text::table! {
    /// The BVH and ASF/AMC readers' strings.
    pub TEXT: Strings {
        at_file: "{path}: {message}", "{path}: {message}";
        at_line: "{path}:{line}: {message}", "{path} の {line} 行目: {message}";
        expected_found: "expected {what}, found {found}", "{what}が必要ですが、{found}でした";
        end_of_file: "the end of the file", "ファイルの終わり";
        quoted: "`{word}`", "`{word}`";
        bvh_with_asf: "a BVH holds its own skeleton; an ASF skeleton is only for AMC files",
            "BVH は自身のスケルトンを持っています。ASF スケルトンは AMC ファイル専用です";
        amc_without_asf: "an AMC motion needs its ASF skeleton (kaiten fk FILE.amc --asf FILE.asf)",
            "AMC モーションには ASF スケルトンが必要です (kaiten fk FILE.amc --asf FILE.asf)";
        unknown_kind: "expected a .bvh file, or a .amc file with its .asf skeleton",
            ".bvh ファイル、または .asf スケルトン付きの .amc ファイルが必要です";
        no_asf: "no matching .asf skeleton next to it; open it with its .asf (kaiten --amc FILE --asf FILE)",
            "同じフォルダに対応する .asf スケルトンがありません。.asf と一緒に開いてください (kaiten --amc FILE --asf FILE)";
        io_os: "{os}", "読み込めませんでした ({os})";
        io_not_found: "{os}", "ファイルが見つかりません ({os})";
        io_denied: "{os}", "読み取りの権限がありません ({os})";
        not_regular: "expected a regular file, found {kind}", "通常のファイルが必要ですが、{kind}でした";
        kind_fifo: "a FIFO (named pipe)", "FIFO (名前付きパイプ)";
        kind_char: "a character device", "キャラクタデバイス";
        kind_block: "a block device", "ブロックデバイス";
        kind_socket: "a socket", "ソケット";
        kind_dir: "a directory", "フォルダ";
        kind_other: "something that is not a regular file", "通常のファイルでないもの";
        too_big: "expected a file of at most {max} bytes (the read limit), found a larger one",
            "ファイルは {max} バイトまで (読み込みの上限) ですが、それより大きいファイルでした";
        utf16_odd: "expected UTF-16 text (as its byte-order mark says), found an odd number of bytes",
            "(バイトオーダーマークのとおり) UTF-16 のテキストが必要ですが、バイト数が奇数でした";
        utf16_surrogate: "expected UTF-16 text (as its byte-order mark says), found an unpaired surrogate {unit}",
            "(バイトオーダーマークのとおり) UTF-16 のテキストが必要ですが、対になっていないサロゲート {unit} がありました";
        joint_limit: "expected at most {max} joints (the joint limit), found {n}",
            "関節は {max} 個まで (関節数の上限) ですが、{n} 個ありました";
        joint_limit_at: "expected at most {max} joints (the joint limit), found more at `{name}`",
            "関節は {max} 個まで (関節数の上限) ですが、`{name}` で超えました";
        channel_limit: "expected at most {max} channels in all (the channel limit), found more at joint `{joint}`",
            "チャンネルは全部で {max} 個まで (チャンネル数の上限) ですが、関節 `{joint}` で超えました";
        name_twice: "expected a joint name used once, found `{name}` again (first on line {first}); kaiten looks joints up by name",
            "関節名は一度ずつしか使えませんが、`{name}` がもう一度ありました (最初は {first} 行目)。kaiten は関節を名前で探します";
        end_site_name: "expected End Site names unlike joint names, found End Site `{name}` and a joint of that name (line {line})",
            "End Site の名前は関節名と別でなければなりませんが、End Site `{name}` と同じ名前の関節があります ({line} 行目)";
        joint_named: "joint `{name}`", "関節 `{name}`";
        name_limit: "expected a name of at most {max} bytes (the name limit), found one of {n} bytes starting `{start}`",
            "名前は {max} バイトまで (名前の長さの上限) ですが、`{start}` で始まる {n} バイトの名前がありました";
        clip_limit: "expected a clip of at most {max} bytes in memory (the clip limit: frames × (28 bytes a joint + 4 a channel)), found {frames} frames × {joints} joints and {channels} channels: {bytes} bytes",
            "クリップはメモリ上で {max} バイトまで (クリップの上限: フレーム数 × (関節ごとに 28 バイト + チャンネルごとに 4 バイト)) ですが、{frames} フレーム × {joints} 関節と {channels} チャンネルで {bytes} バイトでした";
        units_after_frames: "expected `:{keyword}` before the first frame (it would reinterpret every frame read), found it after frame {frame}",
            "`:{keyword}` は最初のフレームより前に必要ですが (読んだすべてのフレームの解釈が変わります)、フレーム {frame} の後にありました";
        end_site_named: "End Site `{name}`", "End Site `{name}`";
        rest_not_finite: "expected offsets whose sum stays finite in f32, found {point} at {at} in the rest pose",
            "オフセットの和が f32 で有限である必要がありますが、レストポーズの {point} が {at} でした";
        fk_not_finite: "expected values whose forward kinematics stays finite in f32, found {point} at a non-finite position in frame {frame}",
            "順運動学 (FK) の結果が f32 で有限になる値が必要ですが、フレーム {frame} の {point} の位置が有限ではありません";
        offset_x: "the OFFSET x value", "OFFSET の x の値";
        offset_y: "the OFFSET y value", "OFFSET の y の値";
        offset_z: "the OFFSET z value", "OFFSET の z の値";
        name_after: "a name after `{after}`", "`{after}` の後の名前";
        channel_count: "a channel count", "チャンネル数";
        channel_count_for: "a channel count from 0 to {max} for joint `{joint}`",
            "関節 `{joint}` のチャンネル数 (0 〜 {max})";
        channel_name: "a channel name", "チャンネル名";
        channel_name_for: "a channel name (Xposition … Zrotation) for joint `{joint}`",
            "関節 `{joint}` のチャンネル名 (Xposition … Zrotation)";
        depth_limit: "expected joints nested at most {max} deep (the depth limit), found `{name}` deeper",
            "関節の入れ子は {max} 段まで (深さの上限) ですが、`{name}` はそれより深くにあります";
        empty_bvh: "expected `HIERARCHY`, found an empty file", "`HIERARCHY` が必要ですが、ファイルが空でした";
        root_before_motion: "expected `ROOT` before `MOTION`", "`MOTION` の前に `ROOT` が必要です";
        end_site_close: "`}` closing the End Site", "End Site を閉じる `}`";
        inside_joint: "`JOINT`, `End Site` or `}` inside joint `{joint}`",
            "関節 `{joint}` の中の `JOINT`、`End Site` または `}`";
        root_motion: "`ROOT` or `MOTION`", "`ROOT` または `MOTION`";
        joint_end_site: "`JOINT`, `End Site` or `}`", "`JOINT`、`End Site` または `}`";
        root_or_motion: "`ROOT` or `MOTION` (is there an extra `}`?)",
            "`ROOT` または `MOTION` (`}` が余分ではありませんか)";
        no_channels: "expected joints with CHANNELS, found none", "CHANNELS のある関節が必要ですが、ありませんでした";
        frame_count: "the frame count", "フレーム数";
        frame_count_range: "a frame count from 1 to {max} after `Frames:`", "`Frames:` の後の 1 〜 {max} のフレーム数";
        frame_limit: "{message} (the frame limit is {max})", "{message} (フレーム数の上限は {max})";
        value_limit: "expected at most {max} channel values in all (the value limit), found {declared} frames of {width} channels declared",
            "チャンネルの値は全部で {max} 個まで (値の数の上限) ですが、{width} チャンネルで {declared} フレームが宣言されています";
        frame_time: "the frame time in seconds", "フレーム時間 (秒)";
        frame_time_range: "a frame time from {min} to {max} seconds after `Frame Time:`",
            "`Frame Time:` の後の {min} 〜 {max} 秒のフレーム時間";
        frame_time_end: "the end of the `Frame Time:` line", "`Frame Time:` の行の終わり";
        frames_short: "expected {declared} frames as `Frames:` declared, found the end of the file after {frames}",
            "`Frames:` の宣言どおり {declared} フレームが必要ですが、{frames} フレームでファイルが終わりました";
        values_more: "expected {width} values on a frame line, found more",
            "フレームの行には {width} 個の値が必要ですが、それより多くありました";
        frame_number: "a number in frame data", "フレームデータの数値";
        values_fewer: "expected {width} values on a frame line, found {n}",
            "フレームの行には {width} 個の値が必要ですが、{n} 個でした";
        no_frames: "a clip needs at least one frame", "クリップには 1 フレーム以上が必要です";
        bad_frame_time: "frame time must be a finite positive number of seconds",
            "フレーム時間は有限の正の秒数でなければなりません";
        shape: "clip arrays do not match the skeleton: {what}", "クリップの配列がスケルトンと合いません: {what}";
        translations_shape: "translations are not frames × joints", "移動量が フレーム × 関節 の数ではありません";
        rotations_shape: "rotations and translations differ in length", "回転と移動量の長さが違います";
        channels_shape: "channels are not frames × channels", "チャンネルの値が フレーム × チャンネル の数ではありません";
        intrinsic_channels: "from_channels needs BVH-style (intrinsic) channels",
            "from_channels には BVH 形式 (内因性) のチャンネルが必要です";
        no_channel: "the skeleton has no channels", "スケルトンにチャンネルがありません";
        exported_intrinsic: "exported channels need BVH-style (intrinsic) channels",
            "書き出すチャンネルには BVH 形式 (内因性) のチャンネルが必要です";
        after_frames: "the end of the file after {declared} frames as `Frames:` declared",
            "`Frames:` の宣言どおり {declared} フレームの後のファイルの終わり";
        end_of_line: "the end of the line", "行の終わり";
        not_text: "expected text, found bytes {bytes}", "テキストが必要ですが、バイト列 {bytes} でした";
        component: "{what} {axis}", "{what}の {axis}";
        end_closing_bone: "`end` closing the bone", "ボーンを閉じる `end`";
        asf_section: "an ASF section (:units, :root, :bonedata, :hierarchy …)",
            "ASF のセクション (:units, :root, :bonedata, :hierarchy …)";
        length_unit: "the length unit", "長さの単位";
        angle_unit: "expected `angle deg` or `angle rad`", "`angle deg` または `angle rad` が必要です";
        root_channels: "root channels TX TY TZ RX RY RZ", "ルートのチャンネル TX TY TZ RX RY RZ";
        root_position: "the root position", "ルートの位置";
        root_orientation: "the root orientation", "ルートの向き";
        root_field: "order, axis, position or orientation in :root",
            ":root の order、axis、position または orientation";
        end_before_begin: "expected `end` before the next `begin`", "次の `begin` の前に `end` が必要です";
        bone_begin: "`begin` of a bone", "ボーンの `begin`";
        bone_no_name: "expected a `name` in the bone ending here", "ここで終わるボーンに `name` が必要です";
        bone_twice: "bone `{name}` is defined twice", "ボーン `{name}` が二度定義されています";
        bone_direction: "the bone direction", "ボーンの方向";
        bone_length: "the bone length", "ボーンの長さ";
        bone_axis: "the bone axis", "ボーンの軸";
        bone_dofs: "bone DOFs rx, ry, rz", "ボーンの自由度 rx, ry, rz";
        bone_field: "a bone field (name, direction, length, axis, dof, limits, end)",
            "ボーンの項目 (name, direction, length, axis, dof, limits, end)";
        empty_asf: "expected an ASF skeleton, found an empty file", "ASF スケルトンが必要ですが、ファイルが空でした";
        bone_unclosed: "expected `end` closing bone `{name}` (begun on line {line}), found the end of the file",
            "ボーン `{name}` ({line} 行目から) を閉じる `end` が必要ですが、ファイルが終わりました";
        no_hierarchy: "expected a `:hierarchy` section, found the end of the file",
            "`:hierarchy` セクションが必要ですが、ファイルが終わりました";
        no_root: "expected a `:root` section (the root's order, axis, position and orientation), found the end of the file",
            "`:root` セクション (ルートの order、axis、position、orientation) が必要ですが、ファイルが終わりました";
        no_dofs: "expected channels to animate (`order` in :root or `dof` in a bone), found none",
            "動かすチャンネル (:root の `order` またはボーンの `dof`) が必要ですが、ありませんでした";
        unknown_bone: "expected a bone named in :bonedata, found `{name}`",
            ":bonedata にあるボーンが必要ですが、`{name}` でした";
        root_as_child: "expected bones under `{parent}`, found `root`: the root has no parent",
            "`{parent}` の下にはボーンが必要ですが、`root` でした。ルートに親はありません";
        second_parent: "bone `{name}` is given a second parent (the first on line {first})",
            "ボーン `{name}` に二つ目の親が指定されています (一つ目は {first} 行目)";
        root_axis_order: "expected a root axis order such as XYZ, found `{order}`",
            "XYZ のようなルートの軸の順序が必要ですが、`{order}` でした";
        bone_depth_limit: "expected bones nested at most {max} deep (the depth limit), found `{name}` deeper",
            "ボーンの入れ子は {max} 段まで (深さの上限) ですが、`{name}` はそれより深くにあります";
        bone_axis_order: "expected an axis order such as XYZ for bone `{name}`, found `{order}`",
            "ボーン `{name}` には XYZ のような軸の順序が必要ですが、`{order}` でした";
        orphan: "bone `{name}` is not in the :hierarchy under root",
            "ボーン `{name}` が :hierarchy でルートの下にありません";
        cycle: "expected every bone to hang from root, found `{name}` in a cycle of parents detached from it ({chain})",
            "すべてのボーンはルートにつながっている必要がありますが、`{name}` はルートから離れた親の循環の中にあります ({chain})";
        bone_missing: "expected a line for bone `{name}` in frame {frame}",
            "フレーム {frame} にボーン `{name}` の行が必要です";
        asf_without_dofs: "expected an ASF skeleton with channels (`order` in :root or `dof` in a bone), found one with none",
            "チャンネル (:root の `order` またはボーンの `dof`) のある ASF スケルトンが必要ですが、チャンネルがありませんでした";
        frame_number_amc: "a frame number", "フレーム番号";
        frame_number_alone: "expected a frame number alone on its line", "フレーム番号は一行に単独で書く必要があります";
        frame_order: "expected frame {want}, found frame {num}", "フレーム {want} が必要ですが、フレーム {num} でした";
        frame_overflow: "expected no frame after frame {prev} (the largest frame number), found frame {num}",
            "フレーム {prev} (最大のフレーム番号) の後にフレームは置けませんが、フレーム {num} がありました";
        amc_frame_limit: "expected at most {max} frames (the frame limit), found more",
            "フレームは {max} 個まで (フレーム数の上限) ですが、それより多くありました";
        amc_value_limit: "expected at most {max} channel values in all (the value limit), found more at frame {frame}",
            "チャンネルの値は全部で {max} 個まで (値の数の上限) ですが、フレーム {frame} で超えました";
        asf_bone: "a bone of the ASF", "ASF のボーン";
        bone_twice_in_frame: "bone `{name}` appears twice in frame {frame}",
            "ボーン `{name}` がフレーム {frame} に二度あります";
        bone_values_more: "expected {want} values for bone `{name}`, found more",
            "ボーン `{name}` には {want} 個の値が必要ですが、それより多くありました";
        bone_number: "a number for bone `{name}`", "ボーン `{name}` の数値";
        bone_values_fewer: "expected {want} values for bone `{name}`, found {got}",
            "ボーン `{name}` には {want} 個の値が必要ですが、{got} 個でした";
        no_amc_frames: "expected AMC frames, found none", "AMC のフレームが必要ですが、ありませんでした";
        amc_fk_not_finite: "expected values whose forward kinematics stays finite in f32, found {point} at a non-finite position in the frame starting here",
            "順運動学 (FK) の結果が f32 で有限になる値が必要ですが、ここから始まるフレームで {point} の位置が有限ではありません";
    }
}
