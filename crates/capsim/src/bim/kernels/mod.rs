//! Axisymmetric ring kernels of Stokes flow, behind one trait so that the panel integrator
//! ([`crate::bim::panel`]) serves every operator: a new operator is one kernel file and one
//! `impl RingKernel`.

pub(crate) mod batch;
pub mod stokeslet;
pub mod stokeslet_batch;
pub mod stresslet;
pub mod stresslet_batch;

pub use stokeslet::Block;

/// A ring kernel `K_αβ(x₀, σ₀; x, σ)` (target (x₀, σ₀), source (x, σ) in the meridian
/// half-plane, components axial/radial) with a logarithmic singularity at coincidence:
/// `K = S + L ln|t − t₀|` along a smooth parametrised source curve, S smooth.
/// The source point carries its outward unit normal `n = (nx, ns)`, which a kernel of the double
/// layer contracts with.
pub trait RingKernel: Sync {
    /// Whether the kernel reads the source normal (a caller may pass `(0, 0)` when not).
    const USES_NORMAL: bool = true;
    /// The kernel block at a non-coincident pair.
    fn block(&self, x0: f64, s0: f64, x: f64, s: f64, n: (f64, f64)) -> Block;
    /// The coefficient block L of `ln|t − t₀|` near the target.
    fn log_part(&self, x0: f64, s0: f64, x: f64, s: f64, n: (f64, f64)) -> Block;
    /// [`RingKernel::block`] and [`RingKernel::log_part`] at the same pair (a kernel may share
    /// their common work).
    fn block_and_log_part(
        &self,
        x0: f64,
        s0: f64,
        x: f64,
        s: f64,
        n: (f64, f64),
    ) -> (Block, Block) {
        (self.block(x0, s0, x, s, n), self.log_part(x0, s0, x, s, n))
    }
    /// `out[j] =` [`RingKernel::block`] at the sources `(x[j], s[j])` with normals `n[j]` (at
    /// most [`stokeslet_batch::BATCH`]); a kernel may evaluate them together.
    fn blocks(&self, x0: f64, s0: f64, x: &[f64], s: &[f64], n: &[(f64, f64)], out: &mut [Block]) {
        for j in 0..out.len() {
            out[j] = self.block(x0, s0, x[j], s[j], n[j]);
        }
    }
    /// `(out[j], log_out[j]) =` [`RingKernel::block_and_log_part`] at the sources
    /// `(x[j], s[j])` with normals `n[j]` (at most [`stokeslet_batch::BATCH`]).
    fn blocks_and_log_parts(
        &self,
        x0: f64,
        s0: f64,
        x: &[f64],
        s: &[f64],
        n: &[(f64, f64)],
        out: &mut [Block],
        log_out: &mut [Block],
    ) {
        for j in 0..out.len() {
            (out[j], log_out[j]) = self.block_and_log_part(x0, s0, x[j], s[j], n[j]);
        }
    }
}

/// The ring Stokeslet M of the single layer, [`stokeslet::ring_stokeslet`].
#[derive(Debug, Clone, Copy, Default)]
pub struct Stokeslet;

impl RingKernel for Stokeslet {
    const USES_NORMAL: bool = false;

    fn block_and_log_part(
        &self,
        x0: f64,
        s0: f64,
        x: f64,
        s: f64,
        _n: (f64, f64),
    ) -> (Block, Block) {
        stokeslet::ring_stokeslet_with_log_part(x0, s0, x, s)
    }

    fn block(&self, x0: f64, s0: f64, x: f64, s: f64, _n: (f64, f64)) -> Block {
        stokeslet::ring_stokeslet(x0, s0, x, s)
    }

    fn blocks(&self, x0: f64, s0: f64, x: &[f64], s: &[f64], _n: &[(f64, f64)], out: &mut [Block]) {
        stokeslet_batch::ring_stokeslets(x0, s0, x, s, out);
    }

    fn blocks_and_log_parts(
        &self,
        x0: f64,
        s0: f64,
        x: &[f64],
        s: &[f64],
        _n: &[(f64, f64)],
        out: &mut [Block],
        log_out: &mut [Block],
    ) {
        stokeslet_batch::ring_stokeslets_with_log_part(x0, s0, x, s, out, log_out);
    }

    fn log_part(&self, x0: f64, s0: f64, x: f64, s: f64, _n: (f64, f64)) -> Block {
        stokeslet::ring_stokeslet_log_part(x0, s0, x, s)
    }
}

/// The ring stresslet Q of the double layer contracted with the source normal, `Q_αβγ n_γ`
/// ([`stresslet::ring_stresslet`]).
#[derive(Debug, Clone, Copy, Default)]
pub struct Stresslet;

impl RingKernel for Stresslet {
    fn block(&self, x0: f64, s0: f64, x: f64, s: f64, n: (f64, f64)) -> Block {
        stresslet::ring_stresslet(x0, s0, x, s, n.0, n.1)
    }

    fn log_part(&self, x0: f64, s0: f64, x: f64, s: f64, n: (f64, f64)) -> Block {
        stresslet::ring_stresslet_log_part(x0, s0, x, s, n.0, n.1)
    }

    fn blocks(&self, x0: f64, s0: f64, x: &[f64], s: &[f64], n: &[(f64, f64)], out: &mut [Block]) {
        stresslet_batch::ring_stresslets(x0, s0, x, s, n, out);
    }
}
