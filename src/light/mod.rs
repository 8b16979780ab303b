//! Triangle lights, side by side: how to sample one from a shading point
//! ([`sampling`], public as `trisample::light_sampling`) and which mapping to sample it
//! with there ([`choice`], public as `trisample::light_choice`). Both take the light as
//! a [`Triangle<3>`](crate::Triangle), whose constructor refuses NaN and infinite
//! vertices once, for every use.

pub mod choice;
pub mod sampling;
