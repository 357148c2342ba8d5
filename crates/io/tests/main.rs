//! Integration tests of meniscus-io: every writer's output is decoded by an independent
//! reader (png and gif crates' decoders, our dump reader, meshio when installed, and a
//! hand-written parse of the VTU header and raw block).

mod io {
    pub mod dump_files;
    pub mod gif_files;
    pub mod image_files;
    pub mod plot_files;
    pub mod vtu_files;
}

use std::path::PathBuf;

/// A fresh folder for one test under cargo's per-target temporary directory.
pub fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("meniscus-io")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}
