//! [`Site`]: a map and what a mission knows of it beyond its cells (its own start, goal and
//! known points, and the obstacles of its Example 2).

use super::obstacles::Shape;
use crate::map::floor::{self, FLOOR_GOAL, FLOOR_KNOWN_POINTS, FLOOR_START};
use crate::map::OccupancyGrid;

/// A map for a mission, with the places and obstacles that come with it.
#[derive(Debug, Clone, PartialEq)]
pub struct Site {
    /// What the robot knows: the map.
    pub map: OccupancyGrid,
    /// The map's own start, m; `None` for maps that have none.
    pub start: Option<[f64; 2]>,
    /// The map's own goal, m.
    pub goal: Option<[f64; 2]>,
    /// The map's known points, where the odometry is corrected, m.
    pub known_points: Vec<[f64; 2]>,
    /// Obstacles the map does not show, for its Example 2; none means that Example 2 closes a
    /// corridor of the first plan instead.
    pub example_obstacles: Vec<Shape>,
}

impl Site {
    /// A map with nothing of its own.
    pub fn new(map: OccupancyGrid) -> Self {
        Self {
            map,
            start: None,
            goal: None,
            known_points: Vec::new(),
            example_obstacles: Vec::new(),
        }
    }

    /// The built-in floor (`builtin:floor`) with its start and goal, its four known points and
    /// the two obstacles of its Example 2.
    pub fn floor() -> Self {
        Self {
            map: floor::floor(),
            start: Some(FLOOR_START),
            goal: Some(FLOOR_GOAL),
            known_points: FLOOR_KNOWN_POINTS.to_vec(),
            example_obstacles: floor_obstacles(),
        }
    }
}

/// Obstacles of the built-in floor's Example 2: a wall closing the cross hallway (so the first
/// plan fails and the robot goes round by the east hallway) and a bin in the north hallway.
pub fn floor_obstacles() -> Vec<Shape> {
    vec![
        Shape::Rect { x0: 19.6, y0: 9.0, x1: 21.2, y1: 9.6 },
        Shape::Circle { x: 28.0, y: 21.4, r: 0.3 },
    ]
}
