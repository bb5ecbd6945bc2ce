//! Validation: a capsule carried from rest through a constriction in the channel's frame
//! (`capsim::tube::passage`, `capsim::tube::transient::TubeMotion::through`).
//!
//! Truths independent of the integration:
//! - volume conservation (the membrane is impermeable; the discrete flux's error only);
//! - the extra pressure drop Δp⁺ two ways, from the end pressures and by the reciprocal
//!   theorem with the particle-free flow of the same constriction, at a state in the throat;
//! - in a straight tube the channel's frame and the frame moving with the centroid describe
//!   one motion: the centroid's velocity at the same time agrees;
//! - (`--ignored`) at small Ca the capsule moves as the rigid sphere at its centroid's place
//!   ([`capsim::tube::rigid`], an independent boundary integral with the force-free
//!   condition), the difference of first order in Ca.

use capsim::geometry::channel::{Constriction, StraightTube, Truncation};
use capsim::problem::LawSpec;
use capsim::tube::passage::{default_path, pass_through};
use capsim::tube::rigid::{solve_rigid, Motion, Spheroid};
use capsim::tube::steady::capsule_in_channel;
use capsim::tube::transient::TubeMotion;
use capsim::tube::TubeResolution;
use capsim_core::budget::Deadline;
use capsim_core::outcome::Status;
use capsim_core::rkc::IntegratorOptions;

const A: f64 = 0.5;

fn options(t_max: f64) -> IntegratorOptions {
    IntegratorOptions {
        t_max,
        atol: 1e-9,
        rtol: 1e-7,
        max_steps: 200_000,
        initial_step: 1e-3,
        deadline: Deadline::none(),
    }
}

fn law() -> Box<dyn capsim::membrane::MembraneLaw> {
    LawSpec::NeoHookean.law_with_prestress(0.05).unwrap()
}

#[test]
fn into_the_throat_the_volume_is_kept_and_the_two_pressure_drops_agree() {
    let channel = Constriction::new(0.7, 1.0).unwrap();
    let (start, _) = default_path(&channel, A);
    let (p, x, r) = capsule_in_channel(
        &channel,
        (A, law(), 0.01, 16),
        (start, 0.0),
        &TubeResolution::default(),
    )
    .unwrap();
    let mut motion = TubeMotion::through(&p, 0.0, 10.0);
    let end = motion.run(x.iter().chain(&r).copied().collect(), &options(10.0));
    assert_eq!(end.stop.status, Status::Passed, "{}", end.stop.reason);
    let v0 = p.reference_volume();
    let drift = motion
        .history
        .iter()
        .map(|s| (s.volume / v0 - 1.0).abs())
        .fold(0.0, f64::max);
    let n = x.len();
    let (xe, re) = (&end.y[..n], &end.y[n..]);
    let flow = p.velocity(xe, re, 1.0);
    let (ends, reciprocal) = p.extra_pressure_drop(xe, re, &flow, 1.0);
    println!(
        "{}: volume drift {drift:.1e}; Δp⁺ {ends:.8} (ends), {reciprocal:.8} (reciprocal)",
        end.stop.reason
    );
    assert!(drift < 2e-6, "{drift:e}");
    // Measured (N = 16): 5e-7 relative.
    assert!(
        (ends - reciprocal).abs() < 5e-6 * ends.abs(),
        "{ends} {reciprocal}"
    );
}

#[test]
fn in_a_straight_tube_the_channel_frame_is_the_moving_frame() {
    let t_max = 1.5;
    let (p, x, r) = capsule_in_channel(
        &StraightTube,
        (A, law(), 0.05, 16),
        (0.0, 4.0),
        &TubeResolution::default(),
    )
    .unwrap();
    let y0: Vec<f64> = x.iter().chain(&r).copied().collect();
    let mut channel = TubeMotion::through(&p, 4.0, t_max);
    channel.run(y0.clone(), &options(t_max));
    let (q, x, r) = capsule_in_channel(
        &StraightTube,
        (A, law(), 0.05, 16),
        (0.0, 0.0),
        &TubeResolution::default(),
    )
    .unwrap();
    let mut moving = TubeMotion::new(&q, 1e-12, t_max);
    moving.run(x.iter().chain(&r).copied().collect(), &options(t_max));
    let (a, b) = (
        channel.history.last().unwrap(),
        moving.history.last().unwrap(),
    );
    println!(
        "t = {} / {}: U = {:.10} (channel's frame, centroid at {:.4}), {:.10} (moving frame); L/2a {:.9}, {:.9}",
        a.time, b.time, a.velocity, a.centroid, b.velocity, a.length, b.length
    );
    assert!((a.time - b.time).abs() < 1e-12);
    // Measured: 1.6e-8 (the wall's panels lie differently about the capsule).
    assert!((a.velocity - b.velocity).abs() < 2e-7, "{a:?} {b:?}");
    // The shapes agree to the integration's tolerance (rtol 1e-7): L/2a 5.4e-7 apart.
    assert!(
        (a.length - b.length).abs() < 5e-6,
        "{} {}",
        a.length,
        b.length
    );
}

#[test]
#[ignore = "two passages, about 2 minutes: cargo test --release -p capsim --test tube_passage -- --ignored"]
fn a_stiff_capsule_moves_as_the_rigid_sphere_through_the_constriction() {
    let channel = Constriction::new(0.8, 1.5).unwrap();
    let path = default_path(&channel, A);
    let truncation = Truncation::around((path.0 - 2.0 * A, path.1 + 2.0 * A), &channel);
    let mut worst = Vec::new();
    for ca in [0.002, 0.001] {
        let passage = pass_through(
            &channel,
            ((A, law(), ca, 16), 1.0),
            path,
            (&TubeResolution::default(), &options(20.0)),
            &mut |_| {},
        )
        .unwrap();
        let mut largest: f64 = 0.0;
        // Past the first relaxation (the rest shape moves with the undisturbed flow).
        for s in passage.history.iter().filter(|s| s.time > 0.3).step_by(10) {
            let sphere = Spheroid {
                centre: s.centroid,
                axial: A,
                radius: A,
            };
            let rigid = solve_rigid(
                &channel,
                &sphere,
                (1.0, Motion::Free),
                truncation,
                &TubeResolution::default(),
            )
            .unwrap();
            largest = largest.max((s.velocity - rigid.velocity).abs());
        }
        println!(
            "Ca = {ca}: largest |U − U_rigid| = {largest:.3e} ({})",
            passage.reason
        );
        worst.push(largest);
    }
    let ratio = worst[0] / worst[1];
    println!("ratio {ratio:.3} (2 at first order in Ca)");
    // Measured (N = 16, throat 0.8 over |x| ≤ 1.5, a/R = 0.5): 5.856e-3 and 2.926e-3, 2.002.
    assert!((ratio - 2.0).abs() < 0.02, "{ratio}");
    assert!(worst[1] < 4e-3, "{worst:?}");
}
