//! The CSV beside a mean-acceleration plot (`meanacc --plot`, `reversal --plot`).

/// `<stem>.csv` beside a picture of `curve`, with its sidecar.
pub(super) fn write_curve(
    picture: &std::path::Path,
    curve: &crate::results::curve::MeanAccelerationCurve,
    p: &crate::params::Nondimensional,
    phi0: crate::params::Phi0,
    velocity: crate::results::Velocity,
) -> anyhow::Result<()> {
    let rows: Vec<usize> = (0..curve.eps.len()).collect();
    crate::output::files::write_table(
        &picture.with_extension("csv"),
        &crate::output::tables::mean_acceleration_curve(curve),
        &rows,
        crate::output::files::Header::Written,
        crate::output::inputs::curve_inputs(p, phi0, velocity),
    )
}
