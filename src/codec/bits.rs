//! Bit packing: values of 0 to 32 bits written least significant bit first into bytes, and read
//! back with every read checked against the end of the buffer.

/// Writes values of up to 32 bits each, least significant bit first, into a byte buffer.
#[derive(Clone, Debug, Default)]
pub struct BitWriter {
    bytes: Vec<u8>,
    acc: u64,
    pending: u32,
}

impl BitWriter {
    /// An empty writer.
    pub fn new() -> BitWriter {
        BitWriter::default()
    }

    /// Appends the low `bits` bits of `value` (`bits` ≤ 32; higher bits of `value` are ignored).
    pub fn write(&mut self, value: u32, bits: u32) {
        debug_assert!(bits <= 32);
        if bits == 0 {
            return;
        }
        let masked = u64::from(value) & ((1u64 << bits) - 1);
        self.acc |= masked << self.pending;
        self.pending += bits;
        while self.pending >= 8 {
            self.bytes.push(self.acc as u8);
            self.acc >>= 8;
            self.pending -= 8;
        }
    }

    /// Appends an f32 as its 32 bits.
    pub fn write_f32(&mut self, value: f32) {
        self.write(value.to_bits(), 32);
    }

    /// Bits written so far.
    pub fn bit_len(&self) -> usize {
        self.bytes.len() * 8 + self.pending as usize
    }

    /// The bytes, the last one padded with zero bits.
    pub fn finish(mut self) -> Vec<u8> {
        if self.pending > 0 {
            self.bytes.push(self.acc as u8);
        }
        self.bytes
    }
}

/// Reads what [`BitWriter`] wrote; a read past the end gives `None` and leaves the position.
#[derive(Clone, Debug)]
pub struct BitReader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> BitReader<'a> {
    /// A reader at the first bit of `bytes`.
    pub fn new(bytes: &'a [u8]) -> BitReader<'a> {
        BitReader { bytes, pos: 0 }
    }

    /// The position, in bits from the start.
    pub fn position(&self) -> usize {
        self.pos
    }

    /// Bits left to read.
    pub fn remaining(&self) -> usize {
        (self.bytes.len() * 8).saturating_sub(self.pos)
    }

    /// Reads `bits` bits (≤ 32), or `None` if fewer are left.
    pub fn read(&mut self, bits: u32) -> Option<u32> {
        debug_assert!(bits <= 32);
        if (bits as usize) > self.remaining() {
            return None;
        }
        let v = read_bits_at(self.bytes, self.pos, bits);
        self.pos += bits as usize;
        Some(v)
    }

    /// Reads an f32 stored as its 32 bits.
    pub fn read_f32(&mut self) -> Option<f32> {
        self.read(32).map(f32::from_bits)
    }

    /// Moves on `bits` bits, or `None` (and no move) if fewer are left.
    pub fn skip(&mut self, bits: usize) -> Option<()> {
        if bits > self.remaining() {
            return None;
        }
        self.pos += bits;
        Some(())
    }
}

/// The `bits` bits (≤ 32) at bit position `pos` of `bytes`; bits past the end read as zero, so
/// the call never reads out of bounds. Random access in the decoder goes through here.
#[inline]
pub fn read_bits_at(bytes: &[u8], pos: usize, bits: u32) -> u32 {
    if bits == 0 {
        return 0;
    }
    let start = pos >> 3;
    let word = match bytes.get(start..start + 8) {
        Some(b) => u64::from_le_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]]),
        None => {
            let mut b = [0u8; 8];
            let tail = bytes.get(start..).unwrap_or(&[]);
            b[..tail.len().min(8)].copy_from_slice(&tail[..tail.len().min(8)]);
            u64::from_le_bytes(b)
        }
    };
    ((word >> (pos & 7)) & ((1u64 << bits) - 1)) as u32
}
