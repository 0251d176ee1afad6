//! The CSV beside a mean-acceleration plot (`meanacc --plot`, `reversal --plot`).

/// `<stem>.csv` beside a picture of `curve`, with its sidecar.
pub(super) fn write_curve(
    picture: &std::path::Path,
    curve: &crate::results::series::MeanAccelerationCurve,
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
        serde_json::json!({
            "parameters": p,
            "phi0": phi0.radians(),
            "phi0_label": phi0.to_string(),
            "velocity": velocity,
            "exact": "asymptotics::exact",
            "series": "the Taylor coefficients of the exact mean acceleration (Cauchy integral), summed to each order",
        }),
    )
}
