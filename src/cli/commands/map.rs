//! `twistcar map`: the reversal-region map over two nondimensional parameters, PNG and CSV.

use super::super::options::MapOptions;
use crate::asymptotics::reversal::{self, Velocity};
use crate::io::write_atomic;

pub fn run(o: MapOptions) -> anyhow::Result<()> {
    let start = std::time::Instant::now();
    let m = reversal::compute(&o.spec);
    let compute_time = start.elapsed();
    write_atomic(&o.csv, m.csv().as_bytes())?;
    let title = format!(
        "Signs of a2, a4 of {} about phi0 = {}",
        if o.spec.velocity == Velocity::V {
            "v"
        } else {
            "v1"
        },
        o.spec.phi0
    );
    crate::figures::map::draw(&o.png, &m, &o.markers, &title)?;
    println!(
        "{} x {} cells in {:.3} s: a2 a4 < 0 on {:.2}% of the map; wrote {} and {}",
        o.spec.nx,
        o.spec.ny,
        compute_time.as_secs_f64(),
        100.0 * m.reversal_fraction(),
        o.png.display(),
        o.csv.display()
    );
    Ok(())
}
