use capsim::membrane::law_from_name;
use capsim::model::Problem;
use capsim::shape::Shape;
use capsim::transient::{run_transient, TransientOptions};
fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let law = law_from_name(&a[0], 0.0, 1.0).unwrap();
    let ca: f64 = a[1].parse().unwrap();
    let m: usize = a[2].parse().unwrap();
    let p = Problem::new(Shape::unit_sphere(), law, ca, m).unwrap();
    let t0 = std::time::Instant::now();
    let mut n = 0;
    let res = run_transient(&p, &TransientOptions::default(), &mut |pt| {
        n += 1;
        if n % 100 == 0 {
            eprintln!(
                "t={:.4} D={:.6} v={:.2e}",
                pt.t, pt.deformation, pt.max_speed
            );
        }
    });
    if std::env::var("DUMP").is_ok() {
        dump(&p, &res.x, &res.r);
    }
    if let Ok(h) = std::env::var("EULER") {
        euler(&p, &res.x, &res.r, h.parse().unwrap(), 2000);
    }
    let v0 = 4.0 * std::f64::consts::PI / 3.0;
    println!(
        "{:?} {} D={:.8} steps={} rej={} evals={} t={:.3} wall={:.2}s vol_drift={:.2e}",
        res.status,
        res.reason,
        p.deformation(&res.x, &res.r),
        res.steps,
        res.rejected,
        res.evaluations,
        res.time,
        t0.elapsed().as_secs_f64(),
        (p.volume(&res.x, &res.r) - v0) / v0
    );
}
#[allow(dead_code)]
fn dump(p: &Problem, x: &[f64], r: &[f64]) {
    let ev = p.evaluate(x, r);
    for j in 0..x.len() {
        let (nx, nr) = ev.geometry.normal[j];
        let (vx, vr) = (ev.velocity.0[j], ev.velocity.1[j]);
        println!(
            "{j:3} x={:.4} r={:.4} vn={:.2e} vt={:.2e} ls={:.4} lp={:.4}",
            x[j],
            r[j],
            vx * nx + vr * nr,
            -vx * nr + vr * nx,
            ev.membrane.stretch_s[j],
            ev.membrane.stretch_phi[j]
        );
    }
}
#[allow(dead_code)]
fn euler(p: &Problem, x: &[f64], r: &[f64], h: f64, n: usize) {
    let (mut x, mut r) = (x.to_vec(), r.to_vec());
    for k in 0..n {
        let ev = p.evaluate(&x, &r);
        let sp = (0..x.len())
            .map(|j| ev.velocity.0[j].hypot(ev.velocity.1[j]))
            .fold(0.0, f64::max);
        if k % (n / 10) == 0 {
            println!(
                "euler k={k} D={:.10} speed={:.3e} V={:.12}",
                p.deformation(&x, &r),
                sp,
                p.volume(&x, &r)
            );
        }
        for j in 0..x.len() {
            x[j] += h * ev.velocity.0[j];
            r[j] += h * ev.velocity.1[j];
        }
    }
}
