//! CPU geometry: the head, scalp coordinates, control hairs and the strand-expansion twin.

pub mod control_hairs;
pub mod head;
pub mod random;
pub mod scalp;
pub mod sdf;
pub mod strands;
