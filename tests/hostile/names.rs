//! Names from files are escaped where printed, and CSV is quoted per RFC 4180.

use super::*;

fn bvh_with(names: &[&str]) -> String {
    let mut s = String::from(
        "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n",
    );
    for n in names {
        s.push_str(&format!("JOINT {n}\n{{\nOFFSET 0 1 0\n}}\n"));
    }
    s.push_str("}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0\n");
    s
}

#[test]
fn a_joint_name_of_terminal_escapes_is_printed_escaped() {
    let dir = scratch("names-ansi");
    let path = dir.join("ansi.bvh");
    let red = "\u{1b}[31mRed\u{1b}[0m";
    std::fs::write(&path, bvh_with(&[red, red])).expect("writes");
    let out = kaiten_capped(&["fk", arg(&path)]);
    assert_eq!(out.status.code(), Some(1));
    let err = stderr(&out);
    assert!(
        !err.contains('\u{1b}'),
        "no escape reaches the terminal: {err:?}"
    );
    assert!(err.contains("\\u{1b}[31mRed"), "{err}");
}

#[test]
fn csv_fields_are_quoted_per_rfc_4180() {
    let dir = scratch("names-csv");
    let path = dir.join("comma.bvh");
    std::fs::write(&path, bvh_with(&["Che,st", "say\"hi\""])).expect("writes");
    let out = kaiten_capped(&["fk", arg(&path)]);
    assert!(out.status.success(), "{}", stderr(&out));
    let csv = String::from_utf8(out.stdout).expect("UTF-8");
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "frame,joint,x,y,z");
    assert_eq!(lines[2], "0,\"Che,st\",0,1,0");
    assert_eq!(lines[3], "0,\"say\"\"hi\"\"\",0,1,0");
}
