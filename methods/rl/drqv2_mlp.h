// The DrQ-v2 MLP blocks with hand-written backward passes on preallocated buffers, for the learner's update
// (methods/rl/README.md, "The update"): no autograd graph, no per-update allocation of the large activations,
// weight gradients written straight into the flat gradient buffers, and only the gradients the update uses.
// Shapes: B batch rows, S input features, F trunk features, H hidden units, K heads, O outputs per head.
// Internal to methods/rl (ATen types); callers hold a torch::NoGradGuard.
#pragma once

#include <ATen/core/Tensor.h>

#include <cstdint>

namespace methods::rl {

// Which GEMM the blocks use: "onednn" (dnnl_sgemm) or "torch" (torch's BLAS; also with PSL_RL_GEMM=torch).
const char* MlpGemmBackend();

// Linear(S -> F) -> LayerNorm(F) -> tanh (the actor's and the critic's trunk).
struct TrunkParams {
  at::Tensor w, b;        // [F, S], [F]
  at::Tensor ln_w, ln_b;  // LayerNorm gain and shift, [F] each
  double ln_eps = 1e-5;
};
// What the trunk's backward needs from its forward, plus its output.
struct TrunkActs {
  at::Tensor u;           // pre-LayerNorm, [B, F]
  at::Tensor ln_out;      // LayerNorm output, [B, F]
  at::Tensor mean, rstd;  // LayerNorm row statistics, [B, 1]
  at::Tensor t;           // tanh output, [B, F]; may be a column block of a wider buffer
  at::Tensor dln;         // workspace, [B, F]
};
// Allocates the activations for `batch` rows; `t` is stored where the caller says (a view it owns).
TrunkActs MakeTrunkActs(int64_t batch, int64_t features, const at::TensorOptions& opt, at::Tensor t);
void TrunkForward(const TrunkParams& p, const at::Tensor& x, TrunkActs* a);
// From dt = dLoss/dt [B, F]: the parameter gradients into `g` (views of a gradient buffer) and, when `dx` is
// defined, dLoss/dx [B, S] into it.
void TrunkBackward(const TrunkParams& p, const at::Tensor& x, const at::Tensor& dt, TrunkActs* a,
                   const TrunkParams* g, at::Tensor dx);

// K parallel MLPs Linear(in -> H) -> [LayerNorm(H)] -> ReLU -> Linear(H -> H) -> [LayerNorm(H)] -> ReLU ->
// Linear(H -> O) on one shared input (the actor: K = 1; the twin critic heads: K = 2; the LayerNorms with
// rl.critic_layernorm). Layer 1 of all heads is one GEMM with their weights stacked [K*H, in]; layers 2 and 3 are
// one GEMM per head, on column blocks of the [B, K*H] activations; each head's LayerNorm normalises its own H
// columns with its own gain and shift. Each head's arithmetic is that of a separate nn::Linear chain.
struct HeadsParams {
  int64_t k = 1;
  at::Tensor w1, b1;  // [K*H, in], [K*H]
  at::Tensor w2, b2;  // [K, H, H], [K, H]
  at::Tensor w3, b3;  // [K, O, H], [K, O]
  // LayerNorm gains and shifts after layers 1 and 2, [K, H] each; undefined: no LayerNorm.
  at::Tensor ln1_w, ln1_b, ln2_w, ln2_b;
  double ln_eps = 1e-5;
  bool layernorm() const { return ln1_w.defined(); }
};
struct HeadsActs {
  at::Tensor h1, h2;    // ReLU outputs, [B, K*H]
  at::Tensor y;         // outputs, [B, K*O]: head j's in columns [j*O, (j+1)*O)
  at::Tensor dh1, dh2;  // workspace, [B, K*H]
  // With LayerNorm: the normalised pre-activations (x - mean) * rstd, [B, K*H], and rstd per row and head, [B, K].
  at::Tensor n1, n2, rstd1, rstd2;
};
HeadsActs MakeHeadsActs(int64_t batch, int64_t k, int64_t hidden, int64_t out, bool layernorm,
                        const at::TensorOptions& opt);
void HeadsForward(const HeadsParams& p, const at::Tensor& x, HeadsActs* a);
// From dy = dLoss/dy [B, K*O]: parameter gradients into `g` when it is not null, and dLoss/dx for the input
// columns [dx_col0, dx_col0 + dx.size(1)) into `dx` when it is defined (the sum over heads).
void HeadsBackward(const HeadsParams& p, const at::Tensor& x, const at::Tensor& dy, HeadsActs* a,
                   const HeadsParams* g, at::Tensor dx, int64_t dx_col0);

}  // namespace methods::rl
