//! [`last_map`]: a bag's last map.

use crate::bag::Bag;
use crate::error::BagError;
use crate::grid::{from_ros, FREE_THRESH, OCCUPIED_THRESH};
use crate::msg::OccupancyGrid as RosGrid;
use wmr_nav::map::{MapParams, OccupancyGrid};

/// The last `nav_msgs/OccupancyGrid` on `topic` (by receive time) as the project's grid. The
/// thresholds are `params`' overrides or map_server's defaults (see [`crate::grid`]); the
/// resolution and cell-size settings of `params` are not applied here.
///
/// # Errors
/// [`BagError::MissingTopic`], [`BagError::WrongType`], [`BagError::Empty`] for a topic without
/// messages, [`BagError::BadMap`] for a map the grid cannot hold, and the reading errors of
/// [`Bag::raw`].
pub fn last_map(bag: &Bag, topic: &str, params: &MapParams) -> Result<OccupancyGrid, BagError> {
    let maps = bag.read::<RosGrid>(topic)?;
    let (_, msg) = maps
        .last()
        .ok_or_else(|| BagError::Empty { path: bag.dir().to_path_buf(), topic: topic.into() })?;
    let occupied = params.occupied_thresh.unwrap_or(OCCUPIED_THRESH);
    let free = params.free_thresh.unwrap_or(FREE_THRESH);
    from_ros(msg, occupied, free).map_err(|reason| BagError::BadMap {
        path: bag.dir().to_path_buf(),
        topic: topic.into(),
        reason,
    })
}
