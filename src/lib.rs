pub mod params;
pub mod model;
pub mod series;
