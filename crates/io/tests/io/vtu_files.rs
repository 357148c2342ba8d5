//! VTU files parsed by hand (XML header + raw appended block) and, when installed, by
//! meshio through `tests/read_vtu.py`.

use crate::scratch;
use meniscus_io::*;
use std::path::Path;
use std::process::Command;

struct Array {
    name: String,
    ty: String,
    comps: usize,
    offset: usize,
}

fn attr(tag: &str, key: &str) -> Option<String> {
    let pat = format!(" {key}=\"");
    let start = tag.find(&pat)? + pat.len();
    let end = tag[start..].find('"')? + start;
    Some(tag[start..end].to_string())
}

/// Parses the header's DataArrays and returns them with the raw block after `_`.
fn parse(bytes: &[u8]) -> (String, Vec<Array>, Vec<u8>) {
    let marker = bytes.windows(2).position(|w| w == b" _").unwrap() + 2;
    let header = String::from_utf8(bytes[..marker].to_vec()).unwrap();
    assert!(header.contains("header_type=\"UInt64\""));
    assert!(header.contains("<AppendedData encoding=\"raw\">"));
    let tail = b"\n  </AppendedData>\n</VTKFile>\n";
    assert!(bytes.ends_with(tail));
    let raw = bytes[marker..bytes.len() - tail.len()].to_vec();
    let mut arrays = Vec::new();
    for tag in header.split("<DataArray").skip(1) {
        let tag = &tag[..tag.find('>').unwrap()];
        if attr(tag, "format").as_deref() != Some("appended") {
            continue;
        }
        arrays.push(Array {
            name: attr(tag, "Name").unwrap_or_default(),
            ty: attr(tag, "type").unwrap(),
            comps: attr(tag, "NumberOfComponents").map_or(1, |c| c.parse().unwrap()),
            offset: attr(tag, "offset").unwrap().parse().unwrap(),
        });
    }
    (header, arrays, raw)
}

fn block<'a>(raw: &'a [u8], a: &Array) -> &'a [u8] {
    let n = u64::from_le_bytes(raw[a.offset..a.offset + 8].try_into().unwrap()) as usize;
    &raw[a.offset + 8..a.offset + 8 + n]
}

fn f64s(b: &[u8]) -> Vec<f64> {
    b.chunks(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
        .collect()
}

fn i64s(b: &[u8]) -> Vec<i64> {
    b.chunks(8)
        .map(|c| i64::from_le_bytes(c.try_into().unwrap()))
        .collect()
}

fn write_sample(path: &Path) {
    let ids = [1i64, 2, 3];
    let types = [1i64, 2, 2];
    let x = [0.0, 0.5, 1.0];
    let y = [1.0, 2.0, 3.0];
    let z = [-1.0, -2.0, -3.0];
    let vx = [0.1, 0.2, 0.3];
    let vy = [1.1, 1.2, 1.3];
    let vz = [2.1, 2.2, 2.3];
    let rho = [1000.0, 1.2, 999.9];
    let meta = FrameMeta {
        step: 100,
        time: 0.25,
        ..Default::default()
    };
    let f = Frame::new(meta)
        .int("id", &ids)
        .int("type", &types)
        .float("x", &x)
        .float("y", &y)
        .float("z", &z)
        .float("vx", &vx)
        .float("vy", &vy)
        .float("vz", &vz)
        .float("c_rho", &rho);
    write_vtu_frame(path, &f).unwrap();
}

#[test]
fn header_and_raw_block_by_hand() {
    let dir = scratch("vtu_hand");
    let path = dir.join("frame_100.vtu");
    write_sample(&path);
    let bytes = std::fs::read(&path).unwrap();
    let (header, arrays, raw) = parse(&bytes);
    assert!(header.contains("<Piece NumberOfPoints=\"3\" NumberOfCells=\"3\">"));
    assert!(header.contains("Name=\"TimeValue\""));
    let get = |name: &str| arrays.iter().find(|a| a.name == name).unwrap();
    let names: Vec<&str> = arrays.iter().map(|a| a.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "id",
            "type",
            "v",
            "c_rho",
            "Points",
            "connectivity",
            "offsets",
            "types"
        ]
    );
    assert_eq!(get("id").ty, "Int64");
    assert_eq!(i64s(block(&raw, get("type"))), vec![1, 2, 2]);
    assert_eq!(get("v").comps, 3);
    assert_eq!(
        f64s(block(&raw, get("v"))),
        vec![0.1, 1.1, 2.1, 0.2, 1.2, 2.2, 0.3, 1.3, 2.3]
    );
    assert_eq!(f64s(block(&raw, get("c_rho"))), vec![1000.0, 1.2, 999.9]);
    assert_eq!(
        f64s(block(&raw, get("Points"))),
        vec![0.0, 1.0, -1.0, 0.5, 2.0, -2.0, 1.0, 3.0, -3.0]
    );
    assert_eq!(i64s(block(&raw, get("connectivity"))), vec![0, 1, 2]);
    assert_eq!(i64s(block(&raw, get("offsets"))), vec![1, 2, 3]);
    assert_eq!(block(&raw, get("types")), &[1, 1, 1]);
    // blocks are contiguous: the last one ends where the raw data ends
    let last = get("types");
    assert_eq!(last.offset + 8 + 3, raw.len());
}

#[test]
fn pvd_is_valid_after_each_frame() {
    let dir = scratch("pvd");
    let mut pvd = PvdSeries::new(dir.join("run.pvd"));
    for (k, t) in [0.0, 0.5].into_iter().enumerate() {
        let f = dir.join(format!("run_{k}.vtu"));
        write_sample(&f);
        pvd.add(t, &f).unwrap();
        let text = std::fs::read_to_string(dir.join("run.pvd")).unwrap();
        assert!(text.ends_with("  </Collection>\n</VTKFile>\n"));
        assert_eq!(text.matches("<DataSet ").count(), k + 1);
        assert!(text.contains(&format!("file=\"run_{k}.vtu\"")));
    }
    assert!(!dir.join("run.pvd.tmp").exists());
}

#[test]
fn meshio_reads_it() {
    let have_meshio = Command::new("python3")
        .args(["-c", "import meshio"])
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false);
    if !have_meshio {
        println!(
            "note: python3 with meshio not found; skipping the meshio check (pip install meshio)"
        );
        return;
    }
    let dir = scratch("vtu_meshio");
    let path = dir.join("frame.vtu");
    write_sample(&path);
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/read_vtu.py");
    let out = Command::new("python3")
        .arg(&script)
        .arg(&path)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "meshio failed:\n{stdout}\n{stderr}");
    assert!(stdout.contains("OK"), "{stdout}");
}
