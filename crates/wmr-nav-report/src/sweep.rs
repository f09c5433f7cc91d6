//! A Monte Carlo sweep's output folder: the run list (`runs.csv`), the manifest (`sweep.json`)
//! and, for a whole or merged sweep, the summary (`summary.json`), box plots of the RMS error
//! per controller and of the paired ratios, and `index.html`.

use std::path::Path;

use wmr_nav_bench::sweep::record::to_csv;
use wmr_nav_bench::sweep::summary::paired;
use wmr_nav_bench::sweep::{
    Manifest, RunRecord, Summary, SweepSpec, MANIFEST_FILE, RUNS_FILE, SUMMARY_FILE,
};

use crate::atomic::write_file;
use crate::csv::format_f64;
use crate::error::Result;
use crate::html::{Better, MetricRow, MetricsTable, Report, Section};
use crate::plot::{BoxGroup, BoxPlot, Figure};

/// Writes the run list and the manifest of a (possibly partial) sweep into `dir`.
///
/// # Errors
/// A file that cannot be written.
pub fn write_runs(dir: &Path, manifest: &Manifest, records: &[RunRecord]) -> Result<()> {
    write_file(dir.join(RUNS_FILE), to_csv(&manifest.spec, records, format_f64).as_bytes())?;
    let mut m = serde_json::to_string_pretty(manifest)?;
    m.push('\n');
    write_file(dir.join(MANIFEST_FILE), m.as_bytes())
}

/// Writes the summary, the figures and `index.html` of a whole sweep into `dir`.
///
/// # Errors
/// A file that cannot be written or a figure that cannot be drawn.
pub fn write_summary(
    dir: &Path,
    spec: &SweepSpec,
    records: &[RunRecord],
    summary: &Summary,
) -> Result<()> {
    let mut s = serde_json::to_string_pretty(summary)?;
    s.push('\n');
    write_file(dir.join(SUMMARY_FILE), s.as_bytes())?;
    let mut report = Report::new("Monte Carlo sweep").subtitle(format!(
        "{} runs: {} {}s x {} scenarios x {} controllers x {} plants x {} seeds, parameter spread {}",
        summary.runs,
        spec.targets.len(),
        spec.kind.key(),
        spec.scenarios.len(),
        spec.controllers.len(),
        spec.plants.len(),
        spec.seeds.len(),
        spec.param_spread
    ));
    for &plant in &spec.plants {
        for target in &spec.targets {
            for &scenario in &spec.scenarios {
                let group = Group { plant: plant.name(), target, scenario: scenario.name() };
                let of = |c| -> Vec<&RunRecord> {
                    records
                        .iter()
                        .filter(|r| {
                            r.plant == plant
                                && &r.target == target
                                && r.scenario == scenario
                                && r.controller == c
                        })
                        .collect()
                };
                report = report.section(group.section(dir, spec, summary, &of)?);
            }
        }
    }
    let report = report.footer(
        "RMS: root mean square of the true position error over the run. p95: nearest-rank 95th \
         percentile. Ratios a / b are paired by seed (same noise, disturbances and plant draw); \
         the interval is the percentile bootstrap of their median (2000 resamples, seeded); the \
         win rate is the fraction of seeds where a's RMS is below b's.",
    );
    report.write(dir.join("index.html"))
}

struct Group<'a> {
    plant: &'a str,
    target: &'a str,
    scenario: &'a str,
}

impl Group<'_> {
    /// The figure's title: the target by its file name (a map's whole path does not fit), its
    /// scenario and its plant.
    fn title(&self) -> String {
        let name = std::path::Path::new(self.target).file_name().and_then(|n| n.to_str());
        format!("{} / {} / {}", name.unwrap_or(self.target), self.scenario, self.plant)
    }

    fn stem(&self, what: &str) -> String {
        let clean = |s: &str| -> String {
            s.chars().map(|c| if c.is_ascii_alphanumeric() || c == '-' { c } else { '_' }).collect()
        };
        format!("{what}_{}_{}_{}", clean(self.target), clean(self.scenario), clean(self.plant))
    }

    fn matches(&self, target: &str, scenario: &str, plant: &str) -> bool {
        self.target == target && self.scenario == scenario && self.plant == plant
    }

    fn section<'r>(
        &self,
        dir: &Path,
        spec: &SweepSpec,
        summary: &Summary,
        of: &dyn Fn(wmr_nav::control::ControllerKind) -> Vec<&'r RunRecord>,
    ) -> Result<Section> {
        let names: Vec<String> = spec.controllers.iter().map(|c| c.name().to_string()).collect();
        let cells: Vec<_> = summary
            .cells
            .iter()
            .filter(|c| self.matches(c.target.name(), c.scenario.name(), c.plant.name()))
            .collect();
        let col = |f: &dyn Fn(&wmr_nav_bench::sweep::Cell) -> f64| -> Vec<f64> {
            cells.iter().map(|c| f(c)).collect()
        };
        let table = MetricsTable::new("Per controller", names.clone())
            .with_row(
                MetricRow::from_values("runs", "", &col(&|c| c.runs as f64)).better(Better::None),
            )
            .with_row(
                MetricRow::from_values("success rate", "", &col(&|c| c.success_rate))
                    .better(Better::Higher),
            )
            .with_row(MetricRow::from_values("RMS median", "mm", &col(&|c| 1e3 * c.rms_median_m)))
            .with_row(MetricRow::from_values("RMS mean", "mm", &col(&|c| 1e3 * c.rms_mean_m)))
            .with_row(MetricRow::from_values("RMS p95", "mm", &col(&|c| 1e3 * c.rms_p95_m)))
            .with_row(MetricRow::from_values(
                "estimate-relative RMS median",
                "mm",
                &col(&|c| 1e3 * c.estimate_rms_median_m),
            ))
            .with_row(
                MetricRow::from_values(
                    "odometry drift RMS median",
                    "mm",
                    &col(&|c| 1e3 * c.odometry_rms_median_m),
                )
                .better(Better::None),
            );
        let mut rms = BoxPlot::new(format!("RMS position error, {}", self.title()), "RMS [mm]");
        for &c in &spec.controllers {
            let v = of(c).iter().map(|r| 1e3 * r.rms_position_error_m).collect();
            rms = rms.with_group(BoxGroup { label: c.name().into(), values: v });
        }
        rms.save(dir, &self.stem("rms"))?;
        let mut section =
            Section::new(format!("{} / {} / {}", self.target, self.scenario, self.plant))
                .metrics(table)
                .figure(&rms, "RMS position error over seeds, per controller")?;
        let pairs: Vec<_> = summary
            .pairs
            .iter()
            .filter(|p| self.matches(p.target.name(), p.scenario.name(), p.plant.name()))
            .collect();
        if pairs.is_empty() {
            return Ok(section);
        }
        let labels: Vec<String> = pairs.iter().map(|p| format!("{} / {}", p.a, p.b)).collect();
        let pv = |f: &dyn Fn(&wmr_nav_bench::sweep::Pair) -> f64| -> Vec<f64> {
            pairs.iter().map(|p| f(p)).collect()
        };
        let ptable = MetricsTable::new("Paired ratios RMS_a / RMS_b over seeds", labels.clone())
            .with_row(MetricRow::from_values("median ratio", "", &pv(&|p| p.median_ratio)))
            .with_row(
                MetricRow::from_values("95 % interval, low", "", &pv(&|p| p.ci95[0]))
                    .better(Better::None),
            )
            .with_row(
                MetricRow::from_values("95 % interval, high", "", &pv(&|p| p.ci95[1]))
                    .better(Better::None),
            )
            .with_row(
                MetricRow::from_values("win rate of a", "", &pv(&|p| p.win_rate))
                    .better(Better::Higher),
            )
            .with_row(MetricRow::from_values(
                "estimate-relative median ratio",
                "",
                &pv(&|p| p.estimate_median_ratio),
            ))
            .with_row(
                MetricRow::from_values(
                    "estimate-relative 95 % interval, low",
                    "",
                    &pv(&|p| p.estimate_ci95[0]),
                )
                .better(Better::None),
            )
            .with_row(
                MetricRow::from_values(
                    "estimate-relative 95 % interval, high",
                    "",
                    &pv(&|p| p.estimate_ci95[1]),
                )
                .better(Better::None),
            );
        let mut ratio =
            BoxPlot::new(format!("Paired RMS ratios, {}", self.title()), "RMS_a / RMS_b")
                .with_reference(1.0);
        for (p, label) in pairs.iter().zip(labels) {
            let (r, _) = paired(&of(p.a), &of(p.b));
            ratio = ratio.with_group(BoxGroup { label, values: r });
        }
        ratio.save(dir, &self.stem("ratio"))?;
        section = section
            .metrics(ptable)
            .figure(&ratio, "Paired ratios over seeds (below 1: a tracks better); dashed: 1")?;
        Ok(section)
    }
}
