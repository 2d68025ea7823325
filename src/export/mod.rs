//! Exchange files: STEP AP214 and IGES 5.3 for surfaces, STL meshes, and
//! DXF R12 and SVG drawings of flat patterns (layers CUT, BEND, RULING,
//! LABEL), written by short writers of our own.
//!
//! This layer uses the projective, curve and surface layers; the unroll
//! layer uses its drawings.
