//! Membrane laws against their strain energies: every law's tensions must equal the derivatives
//! of its energy, `T₁ = (1/λ₂) ∂W/∂λ₁`, `T₂ = (1/λ₁) ∂W/∂λ₂` (Green & Adkins 1960), checked by
//! central finite differences over a grid of stretches; plus the small-strain moduli
//! (reference/physics.md §0: Mooney K_s = E_s for every ψ', Skalak K_s = G_s(1 + 2C)).

use capsim::membrane::{law_from_name, MembraneLaw};

fn laws() -> Vec<Box<dyn MembraneLaw>> {
    vec![
        law_from_name("neo-hookean", 0.0, 0.0).unwrap(),
        law_from_name("mooney", 0.3, 0.0).unwrap(),
        law_from_name("mooney", 1.0, 0.0).unwrap(),
        law_from_name("skalak", 0.0, 0.0).unwrap(),
        law_from_name("skalak", 0.0, 10.0).unwrap(),
        law_from_name("drop", 0.0, 0.0).unwrap(),
    ]
}

#[test]
fn tensions_are_energy_derivatives() {
    let h = 1e-5;
    for law in laws() {
        for &l1 in &[0.6, 0.9, 1.0, 1.3, 2.2, 3.5] {
            for &l2 in &[0.5, 0.8, 1.0, 1.2, 2.0] {
                let (t1, t2) = law.tensions(l1, l2);
                let dw1 =
                    (law.strain_energy(l1 + h, l2) - law.strain_energy(l1 - h, l2)) / (2.0 * h);
                let dw2 =
                    (law.strain_energy(l1, l2 + h) - law.strain_energy(l1, l2 - h)) / (2.0 * h);
                let tol = 1e-7 * (1.0 + t1.abs().max(t2.abs()));
                assert!(
                    (t1 - dw1 / l2).abs() < tol,
                    "{} T1 at ({l1}, {l2}): {t1} vs {}",
                    law.name(),
                    dw1 / l2
                );
                assert!(
                    (t2 - dw2 / l1).abs() < tol,
                    "{} T2 at ({l1}, {l2}): {t2} vs {}",
                    law.name(),
                    dw2 / l1
                );
            }
        }
    }
}

#[test]
fn reference_state_is_stress_free_for_elastic_laws() {
    for law in laws().into_iter().filter(|l| !l.is_fluid()) {
        let (t1, t2) = law.tensions(1.0, 1.0);
        assert!(t1.abs() < 1e-15 && t2.abs() < 1e-15, "{}", law.name());
    }
}

#[test]
fn small_strain_area_modulus() {
    // Isotropic stretch λ = 1 + e: T ≈ K_s (2e) with K_s = 1 (Mooney, units E_s) and
    // K_s = (1 + 2C)/3 (Skalak, G_s = 1/3).
    let e = 1e-6;
    for (name, c, ks) in [("mooney", 0.0, 1.0), ("skalak", 2.0, 5.0 / 3.0)] {
        let law = law_from_name(name, 0.7, c).unwrap();
        let (t, _) = law.tensions(1.0 + e, 1.0 + e);
        assert!(
            (t / (2.0 * e) - ks).abs() < 1e-5,
            "{name}: {}",
            t / (2.0 * e)
        );
    }
}
