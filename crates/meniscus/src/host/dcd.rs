//! The binary DCD trajectory format (CHARMM/NAMD layout, as LAMMPS `dump dcd` writes it):
//! Fortran-style records (each framed by its byte length as a 32-bit integer), a header
//! with the frame count, a title record, the atom count, then per frame the unit cell
//! (six doubles: a, cos γ, b, cos β, cos α, c) and x, y, z as 32-bit floats.

use std::fs::File;
use std::io::{Seek, SeekFrom, Write};

/// A DCD file being written.
pub struct DcdWriter {
    file: File,
    natoms: usize,
    frames: u32,
    first_step: u64,
    every: u64,
}

fn record(out: &mut Vec<u8>, body: &[u8]) {
    out.extend_from_slice(&(body.len() as i32).to_le_bytes());
    out.extend_from_slice(body);
    out.extend_from_slice(&(body.len() as i32).to_le_bytes());
}

impl DcdWriter {
    /// Creates the file (the header is written with the first frame).
    pub fn create(path: &str, every: u64) -> std::io::Result<Self> {
        Ok(DcdWriter {
            file: File::create(path)?,
            natoms: 0,
            frames: 0,
            first_step: 0,
            every,
        })
    }

    fn header(&self, dt: f64) -> Vec<u8> {
        let mut h = Vec::with_capacity(84);
        h.extend_from_slice(b"CORD");
        let ints = [
            self.frames as i32,
            self.first_step as i32,
            self.every as i32,
            (self.first_step + self.every * self.frames.saturating_sub(1) as u64) as i32,
            0,
            0,
            0,
            0,
            0,
        ];
        for i in ints {
            h.extend_from_slice(&i.to_le_bytes());
        }
        h.extend_from_slice(&(dt as f32).to_le_bytes());
        h.extend_from_slice(&1i32.to_le_bytes()); // unit cell present
        for _ in 0..8 {
            h.extend_from_slice(&0i32.to_le_bytes());
        }
        h.extend_from_slice(&24i32.to_le_bytes()); // CHARMM version
        let mut out = Vec::new();
        record(&mut out, &h);
        let mut t = Vec::new();
        t.extend_from_slice(&2i32.to_le_bytes());
        let mut l1 = [b' '; 80];
        let s1 = b"Created by meniscus (LAMMPS-compatible SPH)";
        l1[..s1.len()].copy_from_slice(s1);
        let l2 = [b' '; 80];
        t.extend_from_slice(&l1);
        t.extend_from_slice(&l2);
        record(&mut out, &t);
        record(&mut out, &(self.natoms as i32).to_le_bytes());
        out
    }

    /// Appends one frame (coordinates sorted by id by the caller) and updates the header.
    pub fn write_frame(
        &mut self,
        step: u64,
        dt: f64,
        len: [f64; 3],
        x: &[f64],
        y: &[f64],
        z: &[f64],
    ) -> std::io::Result<()> {
        if self.frames == 0 {
            self.natoms = x.len();
            self.first_step = step;
            let h = self.header(dt);
            self.file.write_all(&h)?;
        } else if x.len() != self.natoms {
            return Err(std::io::Error::other(
                "dump dcd: the number of atoms changed",
            ));
        }
        let mut out = Vec::with_capacity(56 + 3 * (4 * x.len() + 8));
        let cell = [len[0], 0.0, len[1], 0.0, 0.0, len[2]];
        let mut c = Vec::new();
        for v in cell {
            c.extend_from_slice(&v.to_le_bytes());
        }
        record(&mut out, &c);
        for col in [x, y, z] {
            let mut b = Vec::with_capacity(4 * col.len());
            for v in col {
                b.extend_from_slice(&(*v as f32).to_le_bytes());
            }
            record(&mut out, &b);
        }
        self.file.seek(SeekFrom::End(0))?;
        self.file.write_all(&out)?;
        self.frames += 1;
        let h = self.header(dt);
        self.file.seek(SeekFrom::Start(0))?;
        self.file.write_all(&h)?;
        self.file.flush()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout() {
        let dir = std::env::temp_dir().join(format!("meniscus-dcd-{}", std::process::id()));
        let p = dir.to_string_lossy().to_string();
        let mut w = DcdWriter::create(&p, 10).unwrap();
        w.write_frame(
            0,
            0.1,
            [1.0, 2.0, 3.0],
            &[0.5, 1.0],
            &[0.0, 1.0],
            &[0.0, 0.0],
        )
        .unwrap();
        w.write_frame(
            10,
            0.1,
            [1.0, 2.0, 3.0],
            &[0.5, 1.0],
            &[0.0, 1.0],
            &[0.0, 0.0],
        )
        .unwrap();
        let b = std::fs::read(&p).unwrap();
        std::fs::remove_file(&p).ok();
        assert_eq!(i32::from_le_bytes(b[0..4].try_into().unwrap()), 84);
        assert_eq!(&b[4..8], b"CORD");
        assert_eq!(i32::from_le_bytes(b[8..12].try_into().unwrap()), 2);
        // header 92 + title 4+4+160+4 + natoms 12, then 2 frames of 56 + 3*(8+8)
        assert_eq!(b.len(), 92 + 172 + 12 + 2 * (56 + 48));
    }
}
