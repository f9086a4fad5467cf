//! The physical world: e-puck bodies, the IR table, sensor readings, collisions.
//! No controller and no fitness live here.
pub mod bearing;
pub mod ir;
pub mod robot;
pub mod sensors;
pub mod vmath;
pub mod world;
