//! Checks an FMU's shared library before it is loaded: an ELF (linux64) or PE (win64)
//! file whose headers, segments and sections all lie inside the file. The dynamic loader
//! maps a library's segments without reading them, so a truncated file would crash the
//! process (SIGBUS) at the first access beyond its end; here it is refused with an error
//! that says which part lies outside.

/// Reads little- or big-endian integers at checked offsets.
struct Bytes<'a> {
    data: &'a [u8],
    big_endian: bool,
}

impl Bytes<'_> {
    /// The `N` bytes at `at`.
    fn get<const N: usize>(&self, at: u64, what: &str) -> Result<[u8; N], String> {
        self.inside(at, N as u64, what)?;
        let start = at as usize; // inside the file, so it fits
        Ok(self.data[start..start + N]
            .try_into()
            .expect("a slice of N bytes"))
    }

    /// The `N`-byte unsigned integer at `at`, in the file's byte order.
    fn uint<const N: usize>(&self, at: u64, what: &str) -> Result<u64, String> {
        let mut b = self.get::<N>(at, what)?;
        if !self.big_endian {
            b.reverse();
        }
        Ok(b.iter().fold(0, |v, &x| v << 8 | x as u64))
    }

    fn u16(&self, at: u64, what: &str) -> Result<u64, String> {
        self.uint::<2>(at, what)
    }

    fn u32(&self, at: u64, what: &str) -> Result<u64, String> {
        self.uint::<4>(at, what)
    }

    fn u64(&self, at: u64, what: &str) -> Result<u64, String> {
        self.uint::<8>(at, what)
    }

    /// A 32- or 64-bit word (ELF's Elf32_Off/Elf64_Off and sizes).
    fn word(&self, wide: bool, at: u64, what: &str) -> Result<u64, String> {
        if wide {
            self.u64(at, what)
        } else {
            self.u32(at, what)
        }
    }

    /// Checks that `offset .. offset + size` lies inside the file.
    fn inside(&self, offset: u64, size: u64, what: &str) -> Result<(), String> {
        match offset.checked_add(size) {
            Some(end) if end <= self.data.len() as u64 => Ok(()),
            _ => Err(format!(
                "{what} (bytes {offset}..{}) lies beyond the end of the file ({} bytes)",
                offset as u128 + size as u128,
                self.data.len()
            )),
        }
    }
}

/// Checks an ELF shared library: identification, type (ET_DYN), and that the program
/// headers, every segment's file image, the section headers and every section with file
/// contents lie inside the file.
pub fn check_elf(data: &[u8]) -> Result<(), String> {
    if data.len() < 16 || &data[..4] != b"\x7fELF" {
        return Err(format!(
            "not an ELF file ({} bytes, no ELF magic)",
            data.len()
        ));
    }
    let wide = match data[4] {
        1 => false,
        2 => true,
        c => return Err(format!("ELF class {c} is neither 32- nor 64-bit")),
    };
    let big_endian = match data[5] {
        1 => false,
        2 => true,
        d => {
            return Err(format!(
                "ELF data encoding {d} is neither little- nor big-endian"
            ))
        }
    };
    let b = Bytes { data, big_endian };
    let header = if wide { 64 } else { 52 };
    b.inside(0, header, "the ELF header")?;
    let e_type = b.u16(16, "e_type")?;
    if e_type != 3 {
        return Err(format!(
            "ELF type {e_type} is not a shared library (ET_DYN = 3)"
        ));
    }
    let (phoff, shoff, rest) = if wide { (32, 40, 52) } else { (28, 32, 40) };
    let phoff = b.word(wide, phoff, "e_phoff")?;
    let shoff = b.word(wide, shoff, "e_shoff")?;
    let phentsize = b.u16(rest + 2, "e_phentsize")?;
    let phnum = b.u16(rest + 4, "e_phnum")?;
    let shentsize = b.u16(rest + 6, "e_shentsize")?;
    let mut shnum = b.u16(rest + 8, "e_shnum")?;
    let mut shstrndx = b.u16(rest + 10, "e_shstrndx")?;
    let (min_ph, min_sh) = if wide { (56, 64) } else { (32, 40) };
    if phnum > 0 {
        if phentsize < min_ph {
            return Err(format!(
                "program header entries of {phentsize} bytes (at least {min_ph})"
            ));
        }
        b.inside(phoff, phnum * phentsize, "the program header table")?;
        for i in 0..phnum {
            let at = phoff + i * phentsize;
            let p_type = b.u32(at, "p_type")?;
            let (offset, filesz) = if wide {
                (b.u64(at + 8, "p_offset")?, b.u64(at + 32, "p_filesz")?)
            } else {
                (b.u32(at + 4, "p_offset")?, b.u32(at + 16, "p_filesz")?)
            };
            if p_type != 0 {
                b.inside(offset, filesz, &format!("segment {i} (type {p_type:#x})"))?;
            }
        }
    }
    if shoff != 0 {
        if shentsize < min_sh {
            return Err(format!(
                "section header entries of {shentsize} bytes (at least {min_sh})"
            ));
        }
        b.inside(shoff, shentsize, "section header 0")?;
        // extended numbering: the real count and string table index are in section 0
        if shnum == 0 {
            shnum = b.word(
                wide,
                shoff + if wide { 32 } else { 20 },
                "sh_size of section 0",
            )?;
        }
        if shstrndx == 0xffff {
            shstrndx = b.u32(shoff + if wide { 40 } else { 24 }, "sh_link of section 0")?;
        }
        let table = shnum
            .checked_mul(shentsize)
            .ok_or_else(|| format!("{shnum} section headers overflow"))?;
        b.inside(shoff, table, "the section header table")?;
        if shstrndx != 0 && shstrndx >= shnum {
            return Err(format!(
                "section name table index {shstrndx} is not among the {shnum} sections"
            ));
        }
        for i in 0..shnum {
            let at = shoff + i * shentsize;
            let sh_type = b.u32(at + 4, "sh_type")?;
            let (offset, size) = if wide {
                (b.u64(at + 24, "sh_offset")?, b.u64(at + 32, "sh_size")?)
            } else {
                (b.u32(at + 16, "sh_offset")?, b.u32(at + 20, "sh_size")?)
            };
            // SHT_NULL and SHT_NOBITS (.bss) occupy no bytes of the file
            if sh_type != 0 && sh_type != 8 {
                b.inside(offset, size, &format!("section {i} (type {sh_type:#x})"))?;
            }
        }
    } else if shnum != 0 {
        return Err(format!(
            "{shnum} sections declared without a section header table"
        ));
    }
    Ok(())
}

/// Checks a PE (Windows DLL): the DOS and PE headers, the optional header, the section
/// table and every section's raw data lie inside the file.
pub fn check_pe(data: &[u8]) -> Result<(), String> {
    if data.len() < 64 || &data[..2] != b"MZ" {
        return Err(format!(
            "not a PE file ({} bytes, no MZ header)",
            data.len()
        ));
    }
    let b = Bytes {
        data,
        big_endian: false,
    };
    let pe = b.u32(0x3c, "e_lfanew")?;
    if b.get::<4>(pe, "the PE signature")? != *b"PE\0\0" {
        return Err(format!("no PE signature at byte {pe}"));
    }
    let coff = pe + 4;
    b.inside(coff, 20, "the COFF header")?;
    let sections = b.u16(coff + 2, "NumberOfSections")?;
    let optional_size = b.u16(coff + 16, "SizeOfOptionalHeader")?;
    let characteristics = b.u16(coff + 18, "Characteristics")?;
    if characteristics & 0x2000 == 0 {
        return Err("the PE file is not a DLL (IMAGE_FILE_DLL not set)".into());
    }
    let optional = coff + 20;
    b.inside(optional, optional_size, "the optional header")?;
    if optional_size >= 2 {
        let magic = b.u16(optional, "the optional header magic")?;
        if magic != 0x10b && magic != 0x20b {
            return Err(format!(
                "optional header magic {magic:#x} is neither PE32 nor PE32+"
            ));
        }
        if optional_size >= 64 {
            let headers = b.u32(optional + 60, "SizeOfHeaders")?;
            b.inside(0, headers, "the headers (SizeOfHeaders)")?;
        }
    }
    let table = optional + optional_size;
    b.inside(table, sections * 40, "the section table")?;
    for i in 0..sections {
        let at = table + i * 40;
        let raw_size = b.u32(at + 16, "SizeOfRawData")?;
        let raw_pointer = b.u32(at + 20, "PointerToRawData")?;
        if raw_size > 0 {
            b.inside(raw_pointer, raw_size, &format!("section {i}"))?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn own_library() -> Vec<u8> {
        // a shared library every Linux machine has: the C library's math part
        let candidates = [
            "/lib/x86_64-linux-gnu/libm.so.6",
            "/usr/lib/x86_64-linux-gnu/libm.so.6",
            "/lib64/libm.so.6",
            "/usr/lib64/libm.so.6",
        ];
        let p = candidates
            .iter()
            .find(|p| std::path::Path::new(p).exists())
            .expect("libm.so.6");
        std::fs::read(p).unwrap()
    }

    #[test]
    fn a_real_library_passes_and_every_truncation_of_it_is_refused() {
        let lib = own_library();
        check_elf(&lib).unwrap();
        for cut in [
            0,
            10,
            63,
            64,
            1000,
            lib.len() / 3,
            lib.len() / 2,
            lib.len() - 1,
        ] {
            let e = check_elf(&lib[..cut]).unwrap_err();
            assert!(
                e.contains("beyond the end") || e.contains("not an ELF"),
                "cut at {cut}: {e}"
            );
        }
    }

    #[test]
    fn a_program_or_a_pe_is_not_an_elf_library() {
        let mut lib = own_library();
        lib[16] = 2; // ET_EXEC
        assert!(check_elf(&lib)
            .unwrap_err()
            .contains("not a shared library"));
        assert!(check_elf(b"MZ\x90\0").unwrap_err().contains("not an ELF"));
    }

    /// A minimal PE32+ DLL: headers, one section of 512 bytes of raw data.
    fn pe_dll() -> Vec<u8> {
        let mut f = vec![0u8; 0x400];
        f[..2].copy_from_slice(b"MZ");
        f[0x3c..0x40].copy_from_slice(&0x80u32.to_le_bytes());
        f[0x80..0x84].copy_from_slice(b"PE\0\0");
        let coff = 0x84;
        f[coff..coff + 2].copy_from_slice(&0x8664u16.to_le_bytes());
        f[coff + 2..coff + 4].copy_from_slice(&1u16.to_le_bytes());
        f[coff + 16..coff + 18].copy_from_slice(&240u16.to_le_bytes());
        f[coff + 18..coff + 20].copy_from_slice(&0x2022u16.to_le_bytes());
        let opt = coff + 20;
        f[opt..opt + 2].copy_from_slice(&0x20bu16.to_le_bytes());
        f[opt + 60..opt + 64].copy_from_slice(&0x200u32.to_le_bytes());
        let sec = opt + 240;
        f[sec..sec + 5].copy_from_slice(b".text");
        f[sec + 16..sec + 20].copy_from_slice(&0x200u32.to_le_bytes());
        f[sec + 20..sec + 24].copy_from_slice(&0x200u32.to_le_bytes());
        f
    }

    #[test]
    fn pe_sections_must_lie_inside_the_file() {
        let dll = pe_dll();
        check_pe(&dll).unwrap();
        let e = check_pe(&dll[..0x300]).unwrap_err();
        assert!(
            e.contains("section 0") && e.contains("beyond the end"),
            "{e}"
        );
        let e = check_pe(&dll[..0x100]).unwrap_err();
        assert!(e.contains("beyond the end"), "{e}");
        let mut exe = dll.clone();
        exe[0x84 + 18] = 0x22;
        exe[0x84 + 19] = 0;
        assert!(check_pe(&exe).unwrap_err().contains("not a DLL"));
    }
}
