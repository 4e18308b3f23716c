//! `designer-check`, the separate checker, on the certificate files of the
//! chained form (`designer --order N --certificate FILE`): parsing the file
//! and re-verifying every statement by full expansion, with the file's size
//! beside the time (the targets: order 6 in ≤ 50 ms, order 50 in ≤ 2 s);
//! and on the three robots' files (`designer robot --model M --certificate
//! FILE`: the chained law of their order with `z(q)`, the input map, the
//! pose and the composed closed loop).
//!
//! `cargo bench --manifest-path generated/bench/Cargo.toml --bench checker`

use std::hint::black_box;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, SamplingMode};

const ORDERS: &[usize] = &[3, 6, 12, 25, 50];

fn benches(c: &mut Criterion) {
    let dirs: Vec<(usize, tempfile::TempDir)> = ORDERS
        .iter()
        .map(|&n| {
            let dir = tempfile::tempdir().expect("a scratch directory");
            let path = dir.path().join("certificate.json");
            let emission =
                designer::Config::new(n).out_dir(dir.path()).certificate(&path).emit().expect("design and write");
            assert!(emission.controller.holds());
            (n, dir)
        })
        .collect();
    let mut group = c.benchmark_group("checker");
    group.sampling_mode(SamplingMode::Flat).sample_size(10).warm_up_time(Duration::from_millis(500));
    for (n, dir) in &dirs {
        let path = dir.path().join("certificate.json");
        let bytes = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
        eprintln!("order {n}: certificate file of {bytes} bytes");
        group.measurement_time(Duration::from_secs(if *n >= 25 { 20 } else { 4 }));
        group.bench_with_input(BenchmarkId::new("chained", n), &path, |b, path| {
            b.iter(|| {
                let report = designer_check::check_file(black_box(path)).expect("the certificate holds");
                assert_eq!(report.statements, 17);
            });
        });
    }
    let robots = [designer::RobotKind::Unicycle, designer::RobotKind::Car, designer::RobotKind::CarTrailer];
    for kind in robots {
        let dir = tempfile::tempdir().expect("a scratch directory");
        let path = dir.path().join("certificate.json");
        let emission =
            designer::Config::robot(kind).out_dir(dir.path()).certificate(&path).emit().expect("design and write");
        assert!(emission.controller.holds());
        let bytes = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
        let statements = designer_check::check_file(&path).expect("the certificate holds").statements;
        eprintln!("{}: certificate file of {bytes} bytes, {statements} statements", kind.module());
        group.measurement_time(Duration::from_secs(4));
        group.bench_with_input(BenchmarkId::new("robot", kind.module()), &path, |b, path| {
            b.iter(|| {
                let report = designer_check::check_file(black_box(path)).expect("the certificate holds");
                assert_eq!(report.statements, statements);
            });
        });
    }
    group.finish();
}

criterion::criterion_group!(checker, benches);
criterion::criterion_main!(checker);
