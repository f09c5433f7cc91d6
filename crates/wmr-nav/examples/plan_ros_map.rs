//! Plans on a ROS map (YAML + PGM) with the band cost layer and D* Lite. Pass a map's YAML file,
//! or let the example write a small one (a 6 m x 4 m room with a wall) to the temp folder.
use wmr_nav::cost::{self, CostParams};
use wmr_nav::map::{self, MapParams};
use wmr_nav::plan::DStarLite;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let yaml = match std::env::args().nth(1) {
        Some(path) => path.into(),
        None => {
            let dir = std::env::temp_dir().join("wmr-nav-example-map");
            std::fs::create_dir_all(&dir)?;
            let (w, h) = (60, 40); // 10 cm cells; border walls and a wall at x = 3 m with a gap
            let wall = |c: usize, r: usize| {
                c == 0 || r == 0 || c == w - 1 || r == h - 1 || (c == 30 && r > 10)
            };
            let mut pgm = format!("P5 {w} {h} 255\n").into_bytes();
            pgm.extend((0..w * h).map(|i| if wall(i % w, i / w) { 0u8 } else { 254 }));
            std::fs::write(dir.join("room.pgm"), pgm)?;
            let meta = "image: room.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
            std::fs::write(dir.join("room.yaml"), meta)?;
            dir.join("room.yaml")
        }
    };
    let grid = map::load(&yaml.display().to_string(), &MapParams::default())?;
    let layer = cost::build(&grid, &CostParams::default(), true)?;
    let cell = |p: [f64; 2]| grid.world_to_cell(p).map(|c| grid.index(c)).ok_or("off the map");
    let (start, goal) = (cell([1.0, 1.0])?, cell([5.0, 1.0])?);
    let mut planner = DStarLite::new(layer.costmap().clone(), start, goal)?;
    match planner.compute().then(|| planner.path()).flatten() {
        Some(path) => println!("{} cells, cost {:.2} cell lengths", path.len(), planner.cost()),
        None => println!("no path"),
    }
    Ok(())
}
