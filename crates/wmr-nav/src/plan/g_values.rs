//! The g values of D* Lite, one `f64` per cell, stored so that zeroed memory means `+inf`: each
//! value is kept as its bit pattern XOR the pattern of `+inf`. A new planner's table is then a
//! zeroed allocation, which the system hands out as untouched pages, and only the cells a search
//! reaches are ever written: building a planner on a large map costs no pass over it.

const INF_BITS: u64 = 0x7ff0_0000_0000_0000;

/// g value per cell, `+inf` until set.
#[derive(Debug, Clone)]
pub(crate) struct GValues {
    stored: Vec<u64>,
}

impl GValues {
    /// `n` values, all `+inf`.
    pub(crate) fn new(n: usize) -> Self {
        Self { stored: vec![0; n] }
    }

    /// Value of cell `i`.
    #[inline(always)]
    pub(crate) fn get(&self, i: u32) -> f64 {
        f64::from_bits(self.stored[i as usize] ^ INF_BITS)
    }

    /// Value of cell `i`, `None` off the table.
    pub(crate) fn try_get(&self, i: usize) -> Option<f64> {
        self.stored.get(i).map(|&b| f64::from_bits(b ^ INF_BITS))
    }

    /// Sets the value of cell `i`.
    #[inline(always)]
    pub(crate) fn set(&mut self, i: u32, g: f64) {
        self.stored[i as usize] = g.to_bits() ^ INF_BITS;
    }

    /// All values back to `+inf` (a fresh zeroed allocation).
    pub(crate) fn reset(&mut self) {
        self.stored = vec![0; self.stored.len()];
    }

    /// Bytes held (capacity-based).
    pub(crate) fn heap_bytes(&self) -> usize {
        self.stored.capacity() * std::mem::size_of::<u64>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn starts_infinite_and_keeps_values() {
        let mut g = GValues::new(4);
        assert!((0..4).all(|i| g.get(i) == f64::INFINITY));
        for (i, v) in [(0, 0.0), (1, 1.5), (2, f64::INFINITY), (3, 1e300)] {
            g.set(i, v);
            assert_eq!(g.get(i).to_bits(), v.to_bits());
        }
        assert_eq!(g.try_get(1), Some(1.5));
        assert_eq!(g.try_get(4), None);
        g.reset();
        assert!((0..4).all(|i| g.get(i) == f64::INFINITY));
    }
}
