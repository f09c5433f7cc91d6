// The fuzz target `id_csv` (fuzz/fuzz_targets/id_csv.rs includes this file) and its corpus
// replay in `cargo test` (./mod.rs). No inner attributes or `//!` here: `include!` forbids them.

use wmr_nav::identify::{identify, IdLog, Measurement};

/// Identification logs (`t,v_cmd,omega_cmd,v,omega`): [`IdLog::from_csv_str`] returns a log that
/// passes its own checks or a one-line error, and never panics; on a short accepted log the
/// identification itself returns a finite K and finite fit figures, or a one-line error.
pub fn check(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    match IdLog::from_csv_str(text) {
        Ok(log) => {
            assert!(log.validate().is_ok());
            assert!(log.t.windows(2).all(|w| w[1] > w[0]), "time not increasing");
            // The output-error fit simulates the whole log per iteration: keep inputs short.
            if log.len() <= 120 {
                match identify(&log, Measurement::Average) {
                    Ok(id) => {
                        assert!(id.k.k.iter().all(|k| k.is_finite()), "{:?}", id.k.k);
                        assert!(id.nrmse.iter().all(|e| !e.is_nan()), "{:?}", id.nrmse);
                        assert_eq!(id.predicted.len(), log.len());
                    }
                    Err(e) => assert!(!e.to_string().contains('\n'), "{e}"),
                }
            }
        }
        Err(e) => assert!(!e.to_string().contains('\n'), "{e}"),
    }
}
