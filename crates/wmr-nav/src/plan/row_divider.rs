//! Row and column of a cell index without a hardware division: the planner needs the coordinates
//! of every vertex it pops (for the heuristic), and a 64-bit `div` costs tens of cycles.
//!
//! For a width `d >= 2` and `n < 2^32`, `floor(n / d) = floor(n * m / 2^64)` with
//! `m = ceil(2^64 / d)`: writing `m = (2^64 + e) / d` with `0 <= e < d` and `n = q d + r`,
//! `n m / 2^64 = q + (r + n e / 2^64) / d`, and `n e / 2^64 < d / 2^32 < 1`, so the fraction stays
//! below `(r + 1) / d <= 1`. Width 1 is handled apart (its `m` would be `2^64`).

/// Exact division of `u32` cell indices by the map's width.
#[derive(Debug, Clone, Copy)]
pub(crate) struct RowDivider {
    width: u32,
    /// `ceil(2^64 / width)`, or 0 for width 1.
    magic: u64,
}

impl RowDivider {
    /// A divider for maps `width` cells wide (`width >= 1`).
    pub(crate) fn new(width: u32) -> Self {
        assert!(width >= 1, "a map is at least one cell wide");
        let magic = if width == 1 { 0 } else { (u64::MAX / u64::from(width)) + 1 };
        Self { width, magic }
    }

    /// `(col, row)` of cell `i`.
    #[inline(always)]
    pub(crate) fn coords(&self, i: u32) -> (u32, u32) {
        if self.magic == 0 {
            return (0, i);
        }
        let row = ((u128::from(i) * u128::from(self.magic)) >> 64) as u32;
        (i - row * self.width, row)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agrees_with_division() {
        let mut s = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            s
        };
        let widths = [1u32, 2, 3, 7, 49, 64, 1000, 1024, 4097, 65_535, 1 << 30, u32::MAX - 1];
        for &w in &widths {
            let d = RowDivider::new(w);
            let mut ns = vec![0u32, 1, w - 1, w, w.saturating_add(1), u32::MAX - 1, u32::MAX];
            ns.extend((0..2000).map(|_| next() as u32));
            for n in ns {
                assert_eq!(d.coords(n), (n % w, n / w), "{n} / {w}");
            }
        }
        for _ in 0..20_000 {
            let w = (next() as u32).max(1);
            let n = next() as u32;
            assert_eq!(RowDivider::new(w).coords(n), (n % w, n / w), "{n} / {w}");
        }
    }
}
