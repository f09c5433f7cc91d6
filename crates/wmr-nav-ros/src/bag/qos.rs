//! [`Qos`]: the offered QoS profile of a topic, as rosbag2 records it (`offered_qos_profiles`),
//! so that `ros2 bag play` offers the same: reliable and volatile by default, transient local for
//! latched topics such as `/map` and `/tf_static`.

/// The history depth rosbag2 records for the topics of a run.
const DEPTH: u32 = 10;

/// rmw's "infinite" duration as rosbag2 writes it (seconds, nanoseconds).
const INFINITE: (u64, u64) = (9_223_372_036, 854_775_807);

/// Durability of a topic's offered QoS.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Durability {
    /// Late subscribers get nothing old (most topics).
    #[default]
    Volatile,
    /// Late subscribers get the last `depth` messages (maps, static transforms).
    TransientLocal,
}

/// The offered QoS of a topic: reliable, keep last `depth`, automatic liveliness, no deadline
/// or lifespan.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Qos {
    /// Durability.
    pub durability: Durability,
    /// History depth.
    pub depth: u32,
}

impl Default for Qos {
    fn default() -> Self {
        Self { durability: Durability::Volatile, depth: DEPTH }
    }
}

impl Qos {
    /// Transient local, depth 1 (a latched topic: `/map`, `/tf_static`).
    pub fn latched() -> Self {
        Self { durability: Durability::TransientLocal, depth: 1 }
    }

    /// The profile as a YAML flow mapping, one element of `offered_qos_profiles` (metadata
    /// version 9: names, not numbers).
    pub fn to_yaml(&self) -> String {
        let dur = match self.durability {
            Durability::Volatile => "volatile",
            Durability::TransientLocal => "transient_local",
        };
        let (s, ns) = INFINITE;
        let inf = format!("{{sec: {s}, nsec: {ns}}}");
        format!(
            "{{history: keep_last, depth: {}, reliability: reliable, durability: {dur}, \
             deadline: {inf}, lifespan: {inf}, liveliness: automatic, \
             liveliness_lease_duration: {inf}, avoid_ros_namespace_conventions: false}}",
            self.depth
        )
    }
}
