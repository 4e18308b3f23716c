//! `designer robot --model unicycle|car`: the robot's change of coordinates
//! to chained form and its input map, certified exactly (issue 14; the
//! controller in the robot's own coordinates is not emitted yet).

use std::process::ExitCode;

use clap::Args;

use crate::error::Error;
use crate::robot::Robot;

/// Flags of `designer robot`.
#[derive(Debug, Args)]
pub struct RobotArgs {
    /// The model: unicycle (x, y, θ; inputs v, ω), car (x, y, θ, φ; inputs v, φ̇; wheelbase L > 0) or car-trailer (x, y, θ0, φ, θ1; inputs v, φ̇; wheelbase L, hitch d > 0).
    #[arg(long, value_name = "MODEL", value_parser = ["unicycle", "car", "car-trailer"])]
    model: String,
}

/// Prints the certificate; exit 0 when every check holds, 1 otherwise.
pub(super) fn run(args: RobotArgs, out: &mut dyn std::io::Write) -> Result<ExitCode, Error> {
    let name = args.model.clone();
    let report = crate::engine::try_run(move || {
        let robot = Robot::by_name(&name).expect("clap checked the model");
        let checks = crate::certificate::transformation::transformation(&robot);
        let mut text = format!("{} in chained coordinates z of order {}\n", robot.title, robot.z.len());
        text.push_str(&format!("  domain: {}\n", robot.domain));
        text.push_str(&crate::report::checks(&checks));
        let holds = checks.iter().all(|c| c.verdict == crate::certificate::Verdict::Holds);
        (text, holds)
    })?;
    let _ = write!(out, "{}", report.0);
    Ok(if report.1 { ExitCode::SUCCESS } else { ExitCode::from(1) })
}
