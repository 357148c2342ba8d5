//! The container of restart files: a header, then named sections, each with its length and
//! a CRC-32 of its name, length and contents (docs/restart.md has the table).

use std::io::{self, Read, Write};

/// The first 16 bytes of every restart file.
pub const MAGIC: &[u8; 16] = b"meniscus-restart";
/// The version of the layout; a reader refuses any other.
pub const VERSION: u32 = 1;
/// Written in the writer's byte order; all numbers are little-endian, so a reader that sees
/// it reversed names the file as written big-endian.
pub const ENDIAN: u32 = 0x0102_0304;
/// Section names are this many bytes, padded with spaces.
pub const TAG: usize = 8;

/// The contents of one section being written.
#[derive(Default)]
pub struct Out {
    buf: Vec<u8>,
}

impl Out {
    /// An empty section body with room for `n` bytes.
    pub fn with_capacity(n: usize) -> Self {
        Out {
            buf: Vec::with_capacity(n),
        }
    }
    /// A byte.
    pub fn u8(&mut self, v: u8) {
        self.buf.push(v);
    }
    /// A u32.
    pub fn u32(&mut self, v: u32) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    /// A u64.
    pub fn u64(&mut self, v: u64) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    /// An i32.
    pub fn i32(&mut self, v: i32) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    /// An f64, every bit.
    pub fn f64(&mut self, v: f64) {
        self.buf.extend_from_slice(&v.to_bits().to_le_bytes());
    }
    /// An optional f64 (a flag byte, then the value).
    pub fn opt_f64(&mut self, v: Option<f64>) {
        self.u8(v.is_some() as u8);
        self.f64(v.unwrap_or(0.0));
    }
    /// A string: its length in bytes, then UTF-8.
    pub fn str(&mut self, s: &str) {
        self.u64(s.len() as u64);
        self.buf.extend_from_slice(s.as_bytes());
    }
    /// A list of strings.
    pub fn strs(&mut self, v: &[String]) {
        self.u64(v.len() as u64);
        v.iter().for_each(|s| self.str(s));
    }
    /// A list of f64.
    pub fn f64s(&mut self, v: &[f64]) {
        self.u64(v.len() as u64);
        v.iter().for_each(|&x| self.f64(x));
    }
}

/// Writes the file header.
pub fn write_header(w: &mut dyn Write) -> io::Result<()> {
    w.write_all(MAGIC)?;
    w.write_all(&VERSION.to_le_bytes())?;
    w.write_all(&ENDIAN.to_le_bytes())
}

/// Writes section `tag` with body `out`.
pub fn write_section(w: &mut dyn Write, tag: &str, out: &Out) -> io::Result<()> {
    let t = tag_bytes(tag);
    let len = (out.buf.len() as u64).to_le_bytes();
    let mut crc = crc32fast::Hasher::new();
    crc.update(&t);
    crc.update(&len);
    crc.update(&out.buf);
    w.write_all(&t)?;
    w.write_all(&len)?;
    w.write_all(&out.buf)?;
    w.write_all(&crc.finalize().to_le_bytes())
}

fn tag_bytes(tag: &str) -> [u8; TAG] {
    let mut t = [b' '; TAG];
    t[..tag.len()].copy_from_slice(tag.as_bytes());
    t
}

/// Reads the header; the error says what is wrong with it.
pub fn read_header(r: &mut dyn Read) -> Result<(), String> {
    let mut h = [0u8; 24];
    r.read_exact(&mut h)
        .map_err(|_| "header: the file is shorter than a restart header".to_string())?;
    if &h[..16] != MAGIC {
        return Err("header: not a meniscus restart file (wrong magic bytes)".into());
    }
    let version = u32::from_le_bytes(h[16..20].try_into().expect("4 bytes"));
    let endian = u32::from_le_bytes(h[20..24].try_into().expect("4 bytes"));
    if endian == ENDIAN.swap_bytes() {
        return Err("header: the file was written with the other byte order".into());
    }
    if endian != ENDIAN {
        return Err("header: corrupted byte-order mark".into());
    }
    if version != VERSION {
        return Err(format!(
            "header: format version {version}; this meniscus reads version {VERSION}"
        ));
    }
    Ok(())
}

/// Reads the next section, which must be `tag`; `left` is the number of bytes left in the
/// file (a corrupted length must not allocate more than the file holds).
pub fn read_section(r: &mut dyn Read, tag: &str, left: &mut u64) -> Result<In, String> {
    let mut head = [0u8; TAG + 8];
    r.read_exact(&mut head)
        .map_err(|_| format!("section {tag}: truncated (the file ends before it)"))?;
    let want = tag_bytes(tag);
    if head[..TAG] != want {
        return Err(format!(
            "section {tag}: found '{}' in its place (corrupted or not this version)",
            String::from_utf8_lossy(&head[..TAG]).trim_end()
        ));
    }
    let len = u64::from_le_bytes(head[TAG..].try_into().expect("8 bytes"));
    *left = left.saturating_sub(head.len() as u64);
    if len.saturating_add(4) > *left {
        return Err(format!(
            "section {tag}: truncated (it says {len} bytes, the file has {} left)",
            left.saturating_sub(4)
        ));
    }
    let mut buf = vec![0u8; len as usize];
    let mut crc_b = [0u8; 4];
    r.read_exact(&mut buf)
        .and_then(|_| r.read_exact(&mut crc_b))
        .map_err(|_| format!("section {tag}: truncated"))?;
    *left -= len + 4;
    let mut crc = crc32fast::Hasher::new();
    crc.update(&head);
    crc.update(&buf);
    if crc.finalize() != u32::from_le_bytes(crc_b) {
        return Err(format!(
            "section {tag}: checksum mismatch (the file is corrupted)"
        ));
    }
    Ok(In {
        tag: tag.to_string(),
        buf,
        at: 0,
    })
}

/// The contents of one section being read; every read names the section when it runs out.
pub struct In {
    tag: String,
    buf: Vec<u8>,
    at: usize,
}

impl In {
    fn take(&mut self, n: usize) -> Result<&[u8], String> {
        if self.buf.len() - self.at < n {
            return Err(format!(
                "section {}: ends in the middle of a value",
                self.tag
            ));
        }
        let s = &self.buf[self.at..self.at + n];
        self.at += n;
        Ok(s)
    }
    /// An error naming this section.
    pub fn bad(&self, what: impl std::fmt::Display) -> String {
        format!("section {}: {what}", self.tag)
    }
    /// A byte.
    pub fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    /// A flag byte.
    pub fn bool(&mut self) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(self.bad(format!("a flag byte is {b}"))),
        }
    }
    /// A u32.
    pub fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().expect("4")))
    }
    /// A u64.
    pub fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().expect("8")))
    }
    /// An i32.
    pub fn i32(&mut self) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.take(4)?.try_into().expect("4")))
    }
    /// An f64.
    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }
    /// An optional f64.
    pub fn opt_f64(&mut self) -> Result<Option<f64>, String> {
        let some = self.bool()?;
        let v = self.f64()?;
        Ok(some.then_some(v))
    }
    /// A count of items of `size` bytes each that must fit in the rest of the section.
    pub fn count(&mut self, size: usize) -> Result<usize, String> {
        let n = self.u64()?;
        let left = (self.buf.len() - self.at) as u64;
        if n.saturating_mul(size.max(1) as u64) > left {
            return Err(self.bad(format!("a count of {n} does not fit in the section")));
        }
        Ok(n as usize)
    }
    /// A string.
    pub fn str(&mut self) -> Result<String, String> {
        let n = self.count(1)?;
        let b = self.take(n)?.to_vec();
        String::from_utf8(b).map_err(|_| self.bad("a name is not UTF-8"))
    }
    /// A list of strings.
    pub fn strs(&mut self) -> Result<Vec<String>, String> {
        let n = self.count(8)?;
        (0..n).map(|_| self.str()).collect()
    }
    /// A list of f64.
    pub fn f64s(&mut self) -> Result<Vec<f64>, String> {
        let n = self.count(8)?;
        (0..n).map(|_| self.f64()).collect()
    }
    /// Checks that the whole section was read.
    pub fn done(&self) -> Result<(), String> {
        if self.at != self.buf.len() {
            return Err(self.bad(format!(
                "{} bytes left over (corrupted or not this version)",
                self.buf.len() - self.at
            )));
        }
        Ok(())
    }
}
