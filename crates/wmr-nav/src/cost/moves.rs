//! Per-cell bytes of allowed moves, kept by the cost layer ([`CostMap::moves`]): bit `k` of a
//! cell's byte is set when move `k` of [`MOVES`] is allowed out of it (both ends not lethal, on the
//! map, and for a diagonal both side cells not lethal: the corner rule). The relation is
//! symmetric, so the same bits give the moves *into* the cell. A planner's inner loop then needs
//! no bounds or corner checks: it walks the set bits, and a neighbour's index is the cell's plus a
//! fixed offset.
//!
//! The bytes are computed once, when the map is built ([`all`]), and recomputed within one cell
//! of every cell whose lethality changes ([`update_around`]), so they always follow the levels.

#[cfg(test)]
use super::costmap::CostMap;
use super::costmap::{LETHAL, MOVES};

/// The allowed moves given which of the eight neighbours (bit `k`: the neighbour by move `k`) are
/// on the map and not lethal: a straight move needs its neighbour, a diagonal one also the two
/// straight neighbours beside it (the corner rule).
const CORNER_RULE: [u8; 256] = corner_rule();

const fn corner_rule() -> [u8; 256] {
    let mut t = [0u8; 256];
    let mut f = 0;
    while f < 256 {
        let mut m = (f & 0x0f) as u8;
        // Diagonals 4..8 are (E, S), (W, S), (W, N), (E, N): straight bits 0 E, 1 S, 2 W, 3 N.
        let sides = [(0, 1), (2, 1), (2, 3), (0, 3)];
        let mut d = 0;
        while d < 4 {
            let need = (1 << (4 + d)) | (1 << sides[d].0) | (1 << sides[d].1);
            if f & need == need {
                m |= 1 << (4 + d);
            }
            d += 1;
        }
        t[f] = m;
        f += 1;
    }
    t
}

/// [`CORNER_RULE`] indexed by the neighbours in reading order (bit `j`: the `j`-th of the
/// north-west, north, north-east, west, east, south-west, south and south-east neighbours),
/// the order in which [`mask_of`] gathers them.
const CORNER_RULE_READING: [u8; 256] = corner_rule_reading();

const fn corner_rule_reading() -> [u8; 256] {
    // Move `k` of [`MOVES`] is the neighbour `READING[k]` in reading order.
    const READING: [usize; 8] = [4, 6, 3, 1, 7, 5, 0, 2];
    let mut t = [0u8; 256];
    let mut r = 0;
    while r < 256 {
        let mut f = 0;
        let mut k = 0;
        while k < 8 {
            f |= ((r >> READING[k]) & 1) << k;
            k += 1;
        }
        t[r] = CORNER_RULE[f];
        r += 1;
    }
    t
}

/// Four levels from index `a` as a little-endian word (byte `j`: the level of cell `a + j`).
#[inline(always)]
fn word(lv: &[u8], a: usize) -> u32 {
    let b: [u8; 4] = lv[a..a + 4].try_into().expect("a slice of four");
    u32::from_le_bytes(b)
}

/// The mask of cell `i` at `(col, row)`, computed from the levels: inline for a cell inside the
/// border (all eight neighbours exist), out of line on the border. Inside, the eight neighbours'
/// levels are read as three words (one per row) and packed into one `u64` in reading order; a
/// byte is lethal when it is `0xFF`, so the bytes of its complement that are not zero are the
/// free neighbours: `((x & 0x7F..) + 0x7F..) | x` has the high bit of every byte that is not
/// zero (no carry crosses a byte), and a multiplication gathers the eight high bits into one
/// byte (the product's terms land on distinct bits, so nothing carries into the top byte).
#[inline(always)]
fn mask_of(lv: &[u8], w: usize, h: usize, i: usize, col: usize, row: usize) -> u8 {
    const _: () = assert!(LETHAL == 0xFF);
    if col.wrapping_sub(1) < w.wrapping_sub(2) && row.wrapping_sub(1) < h.wrapping_sub(2) {
        if lv[i] == LETHAL {
            return 0;
        }
        let n = u64::from(word(lv, i - w - 1)) & 0xFF_FFFF;
        let m = u64::from(word(lv, i - 1));
        // From one cell early, so that the word never reads past the map's last cell.
        let s = u64::from(word(lv, i + w - 2)) >> 8;
        let v = n | (m & 0xFF) << 24 | (m >> 16 & 0xFF) << 32 | s << 40;
        let x = !v;
        const LOW7: u64 = 0x7F7F_7F7F_7F7F_7F7F;
        let free = (((x & LOW7) + LOW7) | x) & !LOW7;
        let r = ((free >> 7).wrapping_mul(0x0102_0408_1020_4080) >> 56) as usize;
        return CORNER_RULE_READING[r];
    }
    mask_on_border(lv, w, h, i, col, row)
}

/// [`mask_of`] for a cell on the map's border (or a map less than three cells wide or high).
#[cold]
#[inline(never)]
fn mask_on_border(lv: &[u8], w: usize, h: usize, i: usize, col: usize, row: usize) -> u8 {
    if lv[i] == LETHAL {
        return 0;
    }
    let on = |dc: i32, dr: i32| {
        let (c, r) = (col as i64 + i64::from(dc), row as i64 + i64::from(dr));
        c >= 0 && r >= 0 && (c as usize) < w && (r as usize) < h
    };
    let f = MOVES.iter().enumerate().fold(0u8, |f, (k, &(dc, dr, _))| {
        let j = (i as i64 + i64::from(dr) * w as i64 + i64::from(dc)) as usize;
        f | (u8::from(on(dc, dr) && lv[j] != LETHAL) << k)
    });
    CORNER_RULE[f as usize]
}

/// The bytes of every cell of a `w x h` map with levels `lv` (row-major).
pub(crate) fn all(w: usize, h: usize, lv: &[u8]) -> Vec<u8> {
    debug_assert_eq!(lv.len(), w * h);
    let mut out = Vec::with_capacity(lv.len());
    for row in 0..h {
        for col in 0..w {
            out.push(mask_of(lv, w, h, row * w + col, col, row));
        }
    }
    out
}

/// Recomputes the bytes within one cell of cell `i` (whose lethality changed).
pub(crate) fn update_around(moves: &mut [u8], w: usize, h: usize, lv: &[u8], i: usize) {
    let (col, row) = (i % w, i / w);
    for r in row.saturating_sub(1)..=(row + 1).min(h - 1) {
        for c in col.saturating_sub(1)..=(col + 1).min(w - 1) {
            moves[r * w + c] = mask_of(lv, w, h, r * w + c, c, r);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn xorshift(s: &mut u64) -> u64 {
        *s ^= *s << 13;
        *s ^= *s >> 7;
        *s ^= *s << 17;
        *s
    }

    /// Inside the border, the packed computation of [`mask_of`] against the generic one of
    /// [`mask_on_border`], for every pattern of lethal cells around a cell and off-lethal levels
    /// of every kind, on maps whose cell is next to the border (the words' extra bytes).
    #[test]
    fn packed_masks_match_the_generic_rule() {
        for (w, h, c, r) in [(3, 3, 1, 1), (4, 3, 2, 1), (3, 4, 1, 2), (5, 5, 2, 2), (4, 4, 2, 2)] {
            for pattern in 0u32..512 {
                let mut lv = vec![0u8; w * h];
                let mut k = 0;
                for rr in r - 1..=r + 1 {
                    for cc in c - 1..=c + 1 {
                        lv[rr * w + cc] = if pattern >> k & 1 == 1 {
                            LETHAL
                        } else {
                            [0, 1, 127, 128, 254][k % 5]
                        };
                        k += 1;
                    }
                }
                let i = r * w + c;
                assert_eq!(
                    mask_of(&lv, w, h, i, c, r),
                    mask_on_border(&lv, w, h, i, c, r),
                    "{w}x{h} {pattern:09b}"
                );
            }
        }
    }

    /// The cost map's bytes give exactly the moves of [`CostMap::neighbor`] (which checks bounds
    /// and corners itself), before and after random level changes.
    #[test]
    fn bytes_match_the_cost_map() {
        let mut s = 99u64;
        for _ in 0..60 {
            let (w, h) = (1 + (xorshift(&mut s) % 7) as usize, 1 + (xorshift(&mut s) % 7) as usize);
            let blocked: Vec<bool> =
                (0..w * h).map(|_| xorshift(&mut s).is_multiple_of(3)).collect();
            let mut m = CostMap::from_blocked(w, h, &blocked);
            for round in 0..4 {
                for i in 0..w * h {
                    let mask = m.moves(i);
                    let mine: Vec<usize> = (0..8).filter(|k| mask >> k & 1 == 1).collect();
                    let theirs: Vec<usize> =
                        (0..8).filter(|&k| m.neighbor(i, k).is_some()).collect();
                    assert_eq!(mine, theirs, "cell {i} of {w}x{h}, round {round}");
                }
                // Flip a few cells, or change a level without changing lethality.
                for _ in 0..3 {
                    let i = (xorshift(&mut s) as usize) % (w * h);
                    let lvl = match xorshift(&mut s) % 3 {
                        0 => 7,
                        _ if m.is_blocked(i) => 0,
                        _ => LETHAL,
                    };
                    m.set_level(i, lvl);
                }
            }
        }
    }
}
