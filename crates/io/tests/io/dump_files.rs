//! `dump custom` and `dump xyz` files on disk: names, padding, appending, reading back.

use crate::scratch;
use meniscus_io::*;

fn frame_data(step: u64) -> (FrameMeta, Vec<i64>, Vec<i64>, Vec<f64>, Vec<f64>) {
    let meta = FrameMeta::new(step, [0.0, 0.0, -0.5], [2.0, 1.0, 0.5]);
    let ids = vec![3, 1, 2];
    let types = vec![2, 1, 1];
    let x = vec![1.5, 0.25, 0.125 + step as f64];
    let rho = vec![1000.0, 999.5, 1.0 / 3.0];
    (meta, ids, types, x, rho)
}

#[test]
fn one_file_per_frame_with_pad() {
    let dir = scratch("dump_pad");
    let pattern = dir.join("dump*.dat").display().to_string();
    let opts = DumpCustomOptions {
        pad: 8,
        sort_by_id: true,
        ..Default::default()
    };
    let mut w = DumpCustomWriter::new(pattern, opts);
    for step in [0u64, 100] {
        let (meta, ids, types, x, rho) = frame_data(step);
        let f = Frame::new(meta)
            .int("id", &ids)
            .int("type", &types)
            .float("x", &x)
            .float("c_rho", &rho);
        let path = w.write_frame(&f).unwrap();
        assert_eq!(path, dir.join(format!("dump{step:08}.dat")));
    }
    let text = std::fs::read_to_string(dir.join("dump00000100.dat")).unwrap();
    let want = "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp pp pp\n\
                0 2\n0 1\n-0.5 0.5\nITEM: ATOMS id type x c_rho\n\
                1 1 0.25 999.5\n2 1 100.125 0.333333\n3 2 1.5 1000\n";
    assert_eq!(text, want);
    let frames = read_dump(dir.join("dump00000100.dat")).unwrap();
    assert_eq!(frames.len(), 1);
    assert_eq!(
        frames[0].column("id"),
        Some(&OwnedColumn::Int(vec![1, 2, 3]))
    );
    assert_eq!(
        frames[0].column_f64("c_rho").unwrap(),
        vec![999.5, 0.333333, 1000.0]
    );
}

#[test]
fn frames_append_without_star_and_round_trip() {
    let dir = scratch("dump_append");
    let path = dir.join("dump.lammpstrj");
    let opts = DumpCustomOptions {
        precision: 17,
        ..Default::default()
    };
    let mut w = DumpCustomWriter::new(path.display().to_string(), opts);
    let mut originals = Vec::new();
    for step in [0u64, 10, 20] {
        let (meta, ids, types, x, rho) = frame_data(step);
        let f = Frame::new(meta)
            .int("id", &ids)
            .int("type", &types)
            .float("x", &x)
            .float("c_rho", &rho);
        w.write_frame(&f).unwrap();
        originals.push((meta, ids, x, rho));
    }
    let frames = read_dump(&path).unwrap();
    assert_eq!(frames.len(), 3);
    for (f, (meta, ids, x, rho)) in frames.iter().zip(&originals) {
        assert_eq!(f.meta.step, meta.step);
        assert_eq!(f.meta.lo, meta.lo);
        assert_eq!(f.meta.hi, meta.hi);
        assert_eq!(f.column("id"), Some(&OwnedColumn::Int(ids.clone())));
        assert_eq!(f.column_f64("x").unwrap(), *x);
        assert_eq!(f.column_f64("c_rho").unwrap(), *rho);
        // writing the frame read back gives the same text
        let mut a = String::new();
        format_dump_custom(
            &mut a,
            &f.as_frame(),
            &DumpCustomOptions {
                precision: 17,
                ..Default::default()
            },
        )
        .unwrap();
        assert!(std::fs::read_to_string(&path).unwrap().contains(&a));
    }
    // a missing file is an error naming it
    let e = read_dump(dir.join("nope.dat")).unwrap_err();
    assert!(e.to_string().contains("nope.dat"), "{e}");
}

#[test]
fn xyz_series_with_elements() {
    let dir = scratch("xyz");
    let path = dir.join("droplet.xyz");
    let opts = XyzOptions {
        elements: vec!["A".into(), "B".into(), "C".into()],
        ..Default::default()
    };
    let mut w = XyzWriter::new(path.display().to_string(), opts);
    for step in [0u64, 5] {
        w.write_frame(&XyzFrame {
            step,
            ids: None,
            types: &[1, 3, 4],
            x: &[0.0, 1.0, 2.0],
            y: &[0.5; 3],
            z: &[0.0; 3],
        })
        .unwrap();
    }
    let text = std::fs::read_to_string(&path).unwrap();
    assert_eq!(
        text,
        "3\nAtoms. Timestep: 0\nA 0 0.5 0\nC 1 0.5 0\n4 2 0.5 0\n\
         3\nAtoms. Timestep: 5\nA 0 0.5 0\nC 1 0.5 0\n4 2 0.5 0\n"
    );
}

#[test]
fn unwritable_path_is_an_error() {
    let mut w = DumpCustomWriter::new("/nonexistent-dir/x/dump*.dat", DumpCustomOptions::default());
    let ids = [1];
    let f = Frame::new(FrameMeta::default()).int("id", &ids);
    let e = w.write_frame(&f).unwrap_err();
    assert!(
        e.to_string().starts_with("/nonexistent-dir/x/dump0.dat: "),
        "{e}"
    );
}
