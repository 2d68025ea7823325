//! Unrolling developables into flat patterns ([Pottmann & Farin 1995],
//! Remark 6.2; [notes](crate::math) §7): the planar map that keeps lengths,
//! angles and areas, with an isometry report measured independently of it.
//!
//! This layer uses the projective, curve, surface and export layers; the
//! design layer does not use it.
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M
