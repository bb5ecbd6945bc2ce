//! Membrane laws against their strain energies: every law's tensions must equal the derivatives
//! of its energy, `T₁ = (1/λ₂) ∂W/∂λ₁`, `T₂ = (1/λ₁) ∂W/∂λ₂` (Green & Adkins 1960), checked by
//! central finite differences (error O(h²) ≈ 1e-10 with h = 1e-5) over a grid of stretches;
//! the closed forms (3.9) at one stretch; and the small-strain moduli (reference/physics.md §0:
//! Mooney K_s = E_s for every ψ', Skalak K_s = G_s(1 + 2C)).

use capsim::membrane::{Laplace, MembraneLaw, Mooney, Skalak};

fn laws() -> Vec<(&'static str, Box<dyn MembraneLaw>)> {
    vec![
        ("neo-Hookean", Box::new(Mooney::new(0.0).unwrap())),
        ("Mooney 0.3", Box::new(Mooney::new(0.3).unwrap())),
        ("Mooney 1", Box::new(Mooney::new(1.0).unwrap())),
        ("Skalak 0", Box::new(Skalak::new(0.0).unwrap())),
        ("Skalak 10", Box::new(Skalak::new(10.0).unwrap())),
        ("drop", Box::new(Laplace)),
    ]
}

#[test]
fn tensions_are_energy_derivatives() {
    let h = 1e-5;
    let mut worst: f64 = 0.0;
    for (name, law) in laws() {
        for &l1 in &[0.6, 0.9, 1.0, 1.3, 2.2, 3.5] {
            for &l2 in &[0.5, 0.8, 1.0, 1.2, 2.0] {
                let (t1, t2) = law.tensions(l1, l2);
                let dw1 =
                    (law.strain_energy(l1 + h, l2) - law.strain_energy(l1 - h, l2)) / (2.0 * h);
                let dw2 =
                    (law.strain_energy(l1, l2 + h) - law.strain_energy(l1, l2 - h)) / (2.0 * h);
                let scale = 1.0 + t1.abs().max(t2.abs());
                let e = ((t1 - dw1 / l2).abs()).max((t2 - dw2 / l1).abs()) / scale;
                assert!(e < 1e-8, "{name} at ({l1}, {l2}): {e:.2e}");
                worst = worst.max(e);
            }
        }
    }
    println!("worst relative difference from the energy derivatives: {worst:.1e}");
}

#[test]
fn closed_forms_at_one_stretch() {
    // (λ_s, λ_φ) = (2, 1/2): J = 1. Mooney (3.9a): σ_ss = (4 − 1)((1 − ψ') + ψ'/4)/3,
    // σ_φφ = (1/4 − 1)((1 − ψ') + 4ψ')/3; Skalak: σ_ss = (2/(3·½))[4 − 1 + (C/4)(1 − 1)] = 4,
    // σ_φφ = (½/(3·2))[¼ − 1 + 4C(1 − 1)] = −1/16.
    let (s, p) = Mooney::new(0.5).unwrap().tensions(2.0, 0.5);
    assert!(
        (s - 0.625).abs() < 1e-15 && (p + 0.625).abs() < 1e-15,
        "{s} {p}"
    );
    let (s, p) = Skalak::new(3.0).unwrap().tensions(2.0, 0.5);
    assert!(
        (s - 4.0).abs() < 1e-15 && (p + 0.0625).abs() < 1e-15,
        "{s} {p}"
    );
}

#[test]
fn reference_state_is_stress_free_for_elastic_laws() {
    for (name, law) in laws().into_iter().filter(|(n, _)| *n != "drop") {
        let (t1, t2) = law.tensions(1.0, 1.0);
        assert!(t1 == 0.0 && t2 == 0.0, "{name}: {t1} {t2}");
    }
}

#[test]
fn small_strain_area_modulus() {
    // Isotropic stretch λ = 1 + e: T = K_s (2e) + O(e²) with K_s = 1 (Mooney, units E_s) and
    // K_s = (1 + 2C)/3 (Skalak, G_s = 1/3); with e = 1e-6 the O(e) relative remainder is ~1e-6.
    let e = 1e-6;
    let laws: [(&str, Box<dyn MembraneLaw>, f64); 2] = [
        ("Mooney 0.7", Box::new(Mooney::new(0.7).unwrap()), 1.0),
        ("Skalak 2", Box::new(Skalak::new(2.0).unwrap()), 5.0 / 3.0),
    ];
    for (name, law, ks) in laws {
        let (t, _) = law.tensions(1.0 + e, 1.0 + e);
        let err = (t / (2.0 * e) - ks).abs() / ks;
        println!("{name}: K_s relative error {err:.1e}");
        assert!(err < 1e-5, "{name}: {}", t / (2.0 * e));
    }
}

#[test]
fn parameters_out_of_range_are_refused() {
    let e = Mooney::new(1.5).unwrap_err();
    assert_eq!((e.parameter, e.value), ("psi", 1.5));
    let e = Skalak::new(-1.0).unwrap_err();
    assert_eq!((e.parameter, e.value), ("skalak_c", -1.0));
    assert!(Skalak::new(f64::NAN).is_err());
}
