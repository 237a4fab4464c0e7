//! Files that are not files: devices, FIFOs and symlinks to them reach no reader, and
//! `kaiten convert` reads its input as the readers do.

use super::*;

fn fifo(dir: &Path, name: &str) -> PathBuf {
    let path = dir.join(name);
    let made = Command::new("mkfifo")
        .arg(&path)
        .status()
        .expect("mkfifo runs");
    assert!(made.success(), "mkfifo");
    path
}

#[test]
fn convert_refuses_devices_and_fifos_before_reading() {
    let dir = scratch("convert-devices");
    let zero = dir.join("zero.txt");
    std::os::unix::fs::symlink("/dev/zero", &zero).expect("a symlink");
    let pipe = fifo(&dir, "pipe.txt");
    for (path, kind) in [
        (zero, "a character device"),
        ("/dev/urandom".into(), "a character device"),
        (pipe, "a FIFO"),
    ] {
        let p = arg(&path).to_string();
        let out = within(Duration::from_secs(60), move || {
            kaiten_capped(&["convert", "--from", "quat", "--to", "rotvec", &p])
        });
        assert_eq!(out.status.code(), Some(1), "{path:?}: {:?}", out.status);
        let err = stderr(&out);
        assert!(
            err.contains("regular file") && err.contains(kind),
            "{path:?}: {err}"
        );
    }
}

#[test]
fn convert_decodes_a_byte_order_mark_and_utf16_as_the_readers_do() {
    let dir = scratch("convert-utf16");
    let text = "0 0 0 1\r\n0 0 1 0\r\n";
    let mut le = vec![0xFF, 0xFE];
    le.extend(text.encode_utf16().flat_map(u16::to_le_bytes));
    let mut be = vec![0xFE, 0xFF];
    be.extend(text.encode_utf16().flat_map(u16::to_be_bytes));
    let mut bom = vec![0xEF, 0xBB, 0xBF];
    bom.extend(text.bytes());
    for (name, bytes) in [("le.txt", le), ("be.txt", be), ("bom.txt", bom)] {
        let path = dir.join(name);
        std::fs::write(&path, &bytes).expect("writes");
        let out = kaiten(&["convert", "--from", "quat", "--to", "rotvec", arg(&path)]);
        assert!(out.status.success(), "{name}: {}", stderr(&out));
        assert_eq!(
            String::from_utf8_lossy(&out.stdout),
            "0 0 0\n0 0 3.141592653589793\n",
            "{name}"
        );
    }
}

#[test]
fn a_settings_file_that_is_a_device_or_a_fifo_is_ignored_without_reading_it() {
    let dir = scratch("settings-devices");
    let zero = dir.join("zero.json");
    std::os::unix::fs::symlink("/dev/zero", &zero).expect("a symlink");
    let pipe = fifo(&dir, "pipe.json");
    for path in [zero, pipe] {
        let p = path.clone();
        let (settings, warning) = within(Duration::from_secs(30), move || {
            kaiten::settings::Settings::load(&p)
        });
        assert_eq!(settings, kaiten::settings::Settings::default());
        let warning = warning.expect("a warning");
        assert!(warning.contains("regular file"), "{path:?}: {warning}");
    }
}

#[test]
fn a_mocap_fifo_does_not_block_and_a_directory_is_refused() {
    let dir = scratch("mocap-fifo");
    let pipe = fifo(&dir, "pipe.bvh");
    let err = within(Duration::from_secs(30), move || {
        kaiten::mocap::load(&pipe, None).expect_err("a FIFO")
    });
    assert!(err.to_string().contains("FIFO"), "{err}");
    let folder = dir.join("folder.bvh");
    std::fs::create_dir_all(&folder).expect("a folder");
    let err = kaiten::mocap::load(&folder, None).expect_err("a folder");
    assert!(err.to_string().contains("directory"), "{err}");
}
