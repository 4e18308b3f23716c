//! A robot's controller in its own coordinates, as a value (issue 14):
//! [`robot`] certifies the robot's change of coordinates
//! (`certificate::transformation`), designs the chained controller of its
//! order, and — when every condition holds — returns the files of
//! `codegen::robot` in the language asked for, with `lib.rs` for Rust.

use std::path::Path;

use super::files::{File, Files};
use super::{Config, Lang};
use crate::certificate::{Check, Verdict};
use crate::codegen::robot::{self as emit, About};
use crate::error::Error;
use crate::robot::Robot;

/// A certified (or refused) robot controller.
#[derive(Debug)]
pub struct RobotController {
    /// The robot's name (`unicycle`, `car`, `car-trailer`).
    pub name: &'static str,
    /// The report: the transformation's checks, in words.
    pub report: String,
    /// Whether every condition holds, the chained controller's included.
    pub holds: bool,
    /// The code, when every condition holds.
    pub files: Option<Files>,
}

/// The Rust module name of a robot (`car_trailer`).
pub fn module_name(robot: &str) -> String {
    robot.replace('-', "_")
}

/// Certifies `model` and, if every condition holds, emits its code in `lang`
/// (for Rust also the `lib.rs` of `dir` declaring it, unless `dir` has a
/// `lib.rs` of its own; for C also the chained law's `epd_orderN` files its
/// files include, so the pair written together is the certified one).
/// `None` for an unknown model.
pub fn robot(model: &str, lang: Lang, dir: &Path) -> Result<Option<RobotController>, Error> {
    let Some(name) = Robot::NAMES.into_iter().find(|m| *m == model) else {
        return Ok(None);
    };
    let order = Robot::order_of(name).expect("a known model");
    let chained = Config::new(order).design()?;
    let chained_holds = chained.holds();
    // Rust embeds the chained module; C includes and ships its files.
    let chained_files = if chained_holds { Some((chained.files(Lang::Rust)?, chained.files(Lang::C)?)) } else { None };
    let dir = dir.to_path_buf();
    let (report, holds, files) = crate::engine::try_run(move || -> Result<_, Error> {
        let robot = Robot::by_name(name).expect("a known model");
        let checks = crate::certificate::transformation::transformation(&robot);
        let mut text = format!("{} in chained coordinates z of order {}\n", robot.title, robot.z.len());
        text.push_str(&format!("  domain: {}\n", robot.domain));
        text.push_str(&crate::report::checks(&checks));
        text.push_str(&format!(
            "  {:<11} the chained law of order {order}: every condition of its certificate\n",
            if chained_holds { "holds" } else { "fails" }
        ));
        let holds = chained_holds && checks.iter().all(|c| c.verdict == Verdict::Holds);
        if !holds {
            return Ok((text, false, None));
        }
        let (chained_rs, chained_c) = chained_files.expect("the chained law holds");
        let chained_text = &chained_rs.get(&format!("order{order}.rs")).expect("orderN.rs").text;
        let about = About { robot: &robot, certificate: certificate_lines(&checks), chained: chained_text };
        let module = module_name(name);
        let files = match lang {
            Lang::Rust => {
                let mut files = vec![File { name: format!("{module}.rs"), text: emit::rust(&about)? }];
                if crate::library::library_is_ours(&dir) {
                    let (orders, others) = crate::library::modules_present(&dir, &module)?;
                    files.push(File {
                        name: "lib.rs".into(),
                        text: crate::codegen::template::library(&orders, &others)?,
                    });
                }
                files
            }
            Lang::C => {
                let mut files: Vec<File> =
                    emit::c(&about)?.into_iter().map(|(name, text)| File { name, text }).collect();
                files.extend(chained_c);
                files
            }
        };
        Ok((text, true, Some(Files::new(lang, files))))
    })??;
    Ok(Some(RobotController { name, report, holds, files }))
}

/// `- robot.chained: … — holds`, as the file's docs list them.
fn certificate_lines(checks: &[Check]) -> Vec<String> {
    checks.iter().map(|c| format!("- {}", c.line())).collect()
}
