#include "methods/rl/drqv2_mlp.h"

#include <ATen/ATen.h>

#ifdef PSL_HAVE_DNNL
#include <oneapi/dnnl/dnnl.h>
#endif

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace methods::rl {
namespace {

// How BLAS sees a 2-D float tensor: 'N' with leading dimension ld when its rows are contiguous, 'T' when its
// columns are (a transposed view). False when neither (then the torch path takes it).
bool BlasLayout(const at::Tensor& t, char* trans, int64_t* ld) {
  if (t.stride(1) == 1 && t.stride(0) >= std::max<int64_t>(1, t.size(1))) {
    *trans = 'N';
    *ld = t.stride(0);
    return true;
  }
  if (t.stride(0) == 1 && t.stride(1) >= std::max<int64_t>(1, t.size(0))) {
    *trans = 'T';
    *ld = t.stride(1);
    return true;
  }
  return false;
}

// True unless the environment sets PSL_RL_GEMM=torch (an A/B switch for benchmarks: the same update on torch's
// BLAS). Read once.
bool UseDnnl() {
  static const bool use = [] {
    const char* v = std::getenv("PSL_RL_GEMM");
    return !(v && std::string(v) == "torch");
  }();
  return use;
}

}  // namespace

const char* MlpGemmBackend() {
#ifdef PSL_HAVE_DNNL
  if (UseDnnl()) return "onednn";
#endif
  return "torch";
}

namespace {

// c = beta * c + a @ b for [M, K] x [K, N] float views (beta 0 or 1). With oneDNN (PSL_HAVE_DNNL) on the CPU this
// is dnnl_sgemm, whose JIT kernels use the widest vector ISA the CPU has whatever OPENBLAS_CORETYPE says
// (methods/rl/README.md, "The update"); otherwise torch's mm/addmm (OpenBLAS).
void Gemm(at::Tensor c, const at::Tensor& a, const at::Tensor& b, float beta) {
#ifdef PSL_HAVE_DNNL
  char ta = 0, tb = 0;
  int64_t lda = 0, ldb = 0;
  if (UseDnnl() && c.is_cpu() && c.stride(1) == 1 && BlasLayout(a, &ta, &lda) && BlasLayout(b, &tb, &ldb)) {
    const dnnl_status_t st = dnnl_sgemm(ta, tb, c.size(0), c.size(1), a.size(1), 1.0f, a.data_ptr<float>(), lda,
                                        b.data_ptr<float>(), ldb, beta, c.data_ptr<float>(), c.stride(0));
    if (st != dnnl_success) throw std::runtime_error("dnnl_sgemm failed with status " + std::to_string(st));
    return;
  }
#endif
  if (beta == 0.0f) at::mm_out(c, a, b);
  else at::addmm_out(c, c, a, b);
}

// out = x @ w^T + b (nn::Linear): the bias broadcast into `out`, then one GEMM accumulating onto it.
void Linear(at::Tensor out, const at::Tensor& x, const at::Tensor& w, const at::Tensor& b) {
  out.copy_(b.expand_as(out));
  Gemm(out, x, w.t(), 1.0f);
}

// Column block j (of width `w`) of a [B, K*w] activation buffer: head j's part, row stride K*w.
at::Tensor Block(const at::Tensor& t, int64_t j, int64_t w) { return t.narrow(1, j * w, w); }

// The LayerNorm + ReLU loops below accumulate in float over one row of H values, each reduction as `omp simd`
// lanes (-fopenmp-simd, this file only: no threads), and the batch loops are compiled twice, for AVX2 and for the
// baseline ISA, the CPU picking one at load time (target_clones): the row loops become 8-wide vector code
// wherever AVX2 exists while the binary still runs everywhere. Against the former double accumulation the
// moments differ by float rounding (about 1e-7 relative at H = 256); tests/rl's autograd references hold.
#define PSL_ROW_INLINE inline __attribute__((always_inline))
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define PSL_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define PSL_CLONES
#endif

// One head's LayerNorm + ReLU on one row of H pre-activations `v`, in place (nn::LayerNorm: biased variance,
// rstd = 1 / sqrt(var + eps), y = (v - mean) * rstd * g + beta; then max(y, 0)); the normalised values go to `n`.
// Moments in two passes. Returns rstd.
PSL_ROW_INLINE float LayerNormReluRow(float* __restrict v, float* __restrict n, const float* __restrict g,
                                      const float* __restrict beta, int64_t h, float eps) {
  float sum = 0.0f;
#pragma omp simd reduction(+ : sum)
  for (int64_t i = 0; i < h; ++i) sum += v[i];
  const float mean = sum / static_cast<float>(h);
  float sq = 0.0f;
#pragma omp simd reduction(+ : sq)
  for (int64_t i = 0; i < h; ++i) sq += (v[i] - mean) * (v[i] - mean);
  const float rstd = 1.0f / std::sqrt(sq / static_cast<float>(h) + eps);
#pragma omp simd
  for (int64_t i = 0; i < h; ++i) {
    n[i] = (v[i] - mean) * rstd;
    const float y = n[i] * g[i] + beta[i];
    v[i] = y > 0.0f ? y : 0.0f;
  }
  return rstd;
}

// Backward of LayerNormReluRow for one row: `d` holds dLoss/d(ReLU output) and receives dLoss/dv; `r` is the ReLU
// output (its mask), `n` the normalised values. Adds this row's gain and shift gradients into dg and db when they
// are not null.
PSL_ROW_INLINE void LayerNormReluRowBackward(float* __restrict d, const float* __restrict r, const float* __restrict n,
                                             float rstd, const float* __restrict g, float* __restrict dg,
                                             float* __restrict db, int64_t h) {
  float s1 = 0.0f, s2 = 0.0f;  // sums of dLoss/dn and of dLoss/dn * n
  if (dg) {
#pragma omp simd reduction(+ : s1, s2)
    for (int64_t i = 0; i < h; ++i) {
      const float dy = r[i] > 0.0f ? d[i] : 0.0f;
      dg[i] += dy * n[i];
      db[i] += dy;
      const float dn = dy * g[i];
      d[i] = dn;
      s1 += dn;
      s2 += dn * n[i];
    }
  } else {
#pragma omp simd reduction(+ : s1, s2)
    for (int64_t i = 0; i < h; ++i) {
      const float dn = (r[i] > 0.0f ? d[i] : 0.0f) * g[i];
      d[i] = dn;
      s1 += dn;
      s2 += dn * n[i];
    }
  }
  const float m1 = s1 / static_cast<float>(h), m2 = s2 / static_cast<float>(h);
#pragma omp simd
  for (int64_t i = 0; i < h; ++i) d[i] = rstd * (d[i] - m1 - n[i] * m2);
}

// The CPU loops of the two functions below over B rows of K heads of H values (layout [B, K*H]).
PSL_CLONES void HeadsLayerNormReluLoops(float* v, float* n, float* rstd, const float* g, const float* beta,
                                        int64_t rows, int64_t k, int64_t h, float eps) {
  for (int64_t b = 0; b < rows; ++b)
    for (int64_t j = 0; j < k; ++j) {
      const int64_t o = (b * k + j) * h;
      rstd[b * k + j] = LayerNormReluRow(v + o, n + o, g + j * h, beta + j * h, h, eps);
    }
}

PSL_CLONES void HeadsLayerNormReluBackwardLoops(float* d, const float* r, const float* n, const float* rstd,
                                                const float* g, float* dg, float* db, int64_t rows, int64_t k,
                                                int64_t h) {
  for (int64_t b = 0; b < rows; ++b)
    for (int64_t j = 0; j < k; ++j) {
      const int64_t o = (b * k + j) * h;
      LayerNormReluRowBackward(d + o, r + o, n + o, rstd[b * k + j], g + j * h, dg ? dg + j * h : nullptr,
                               db ? db + j * h : nullptr, h);
    }
}

// Per head LayerNorm + ReLU of the [B, K*H] pre-activations `v`, in place; gains and shifts g, beta [K, H]; the
// normalised values into n [B, K*H], rstd into [B, K]. The CPU runs the row loops; other devices torch's ops.
void HeadsLayerNormRelu(at::Tensor v, const at::Tensor& g, const at::Tensor& beta, double eps, at::Tensor n,
                        at::Tensor rstd) {
  const int64_t rows = v.size(0), k = g.size(0), h = g.size(1);
  if (!v.is_cpu()) {
    const at::Tensor x = v.view({rows, k, h});
    auto [var, mean] = at::var_mean(x, {2}, /*unbiased=*/false, /*keepdim=*/true);
    const at::Tensor r = (var + eps).rsqrt_();
    n.view({rows, k, h}).copy_((x - mean) * r);
    rstd.copy_(r.view({rows, k}));
    at::relu_out(v, (n.view({rows, k, h}) * g + beta).view({rows, k * h}));
    return;
  }
  HeadsLayerNormReluLoops(v.data_ptr<float>(), n.data_ptr<float>(), rstd.data_ptr<float>(), g.data_ptr<float>(),
                          beta.data_ptr<float>(), rows, k, h, static_cast<float>(eps));
}

// Backward of HeadsLayerNormRelu: d [B, K*H] holds dLoss/d(ReLU output) and receives dLoss/dv; r is the ReLU
// output. The gain and shift gradients [K, H] go into dg and db when they are defined.
void HeadsLayerNormReluBackward(at::Tensor d, const at::Tensor& r, const at::Tensor& n, const at::Tensor& rstd,
                                const at::Tensor& g, at::Tensor dg, at::Tensor db) {
  const int64_t rows = d.size(0), k = g.size(0), h = g.size(1);
  const bool params = dg.defined();
  if (!d.is_cpu()) {
    const at::Tensor dy = (d * (r > 0)).view({rows, k, h}), xn = n.view({rows, k, h});
    if (params) {
      at::sum_out(dg, dy * xn, {0});
      at::sum_out(db, dy, {0});
    }
    const at::Tensor dn = dy * g;
    const at::Tensor dv = rstd.view({rows, k, 1}) *
                          (dn - dn.mean({2}, true) - xn * (dn * xn).mean({2}, true));
    d.copy_(dv.view({rows, k * h}));
    return;
  }
  if (params) {
    dg.zero_();
    db.zero_();
  }
  HeadsLayerNormReluBackwardLoops(d.data_ptr<float>(), r.data_ptr<float>(), n.data_ptr<float>(),
                                  rstd.data_ptr<float>(), g.data_ptr<float>(), params ? dg.data_ptr<float>() : nullptr,
                                  params ? db.data_ptr<float>() : nullptr, rows, k, h);
}

}  // namespace

TrunkActs MakeTrunkActs(int64_t batch, int64_t features, const at::TensorOptions& opt, at::Tensor t) {
  TrunkActs a;
  a.u = at::empty({batch, features}, opt);
  a.ln_out = at::empty({batch, features}, opt);
  a.mean = at::empty({batch, 1}, opt);
  a.rstd = at::empty({batch, 1}, opt);
  a.dln = at::empty({batch, features}, opt);
  a.t = std::move(t);
  return a;
}

void TrunkForward(const TrunkParams& p, const at::Tensor& x, TrunkActs* a) {
  Linear(a->u, x, p.w, p.b);
  at::native_layer_norm_out(a->ln_out, a->mean, a->rstd, a->u, {p.w.size(0)}, p.ln_w, p.ln_b, p.ln_eps);
  at::tanh_out(a->t, a->ln_out);
}

void TrunkBackward(const TrunkParams& p, const at::Tensor& x, const at::Tensor& dt, TrunkActs* a,
                   const TrunkParams* g, at::Tensor dx) {
  at::tanh_backward_out(a->dln, dt, a->t);
  // dLoss/du goes into ln_out, which the backward no longer needs.
  at::Tensor du = a->ln_out, gw = g->ln_w, gb = g->ln_b;
  at::native_layer_norm_backward_out(du, gw, gb, a->dln, a->u, {p.w.size(0)}, a->mean, a->rstd, p.ln_w, p.ln_b,
                                     {true, true, true});
  at::Tensor b = g->b;
  Gemm(g->w, du.t(), x, 0.0f);
  at::sum_out(b, du, {0});
  if (dx.defined()) Gemm(dx, du, p.w, 0.0f);
}

HeadsActs MakeHeadsActs(int64_t batch, int64_t k, int64_t hidden, int64_t out, bool layernorm,
                        const at::TensorOptions& opt) {
  HeadsActs a;
  for (at::Tensor* t : {&a.h1, &a.h2, &a.dh1, &a.dh2}) *t = at::empty({batch, k * hidden}, opt);
  a.y = at::empty({batch, k * out}, opt);
  if (layernorm) {
    a.n1 = at::empty({batch, k * hidden}, opt);
    a.n2 = at::empty({batch, k * hidden}, opt);
    a.rstd1 = at::empty({batch, k}, opt);
    a.rstd2 = at::empty({batch, k}, opt);
  }
  return a;
}

void HeadsForward(const HeadsParams& p, const at::Tensor& x, HeadsActs* a) {
  const int64_t h = p.w2.size(1), o = p.w3.size(1);
  Linear(a->h1, x, p.w1, p.b1);
  if (p.layernorm()) HeadsLayerNormRelu(a->h1, p.ln1_w, p.ln1_b, p.ln_eps, a->n1, a->rstd1);
  else a->h1.relu_();
  for (int64_t j = 0; j < p.k; ++j) Linear(Block(a->h2, j, h), Block(a->h1, j, h), p.w2[j], p.b2[j]);
  if (p.layernorm()) HeadsLayerNormRelu(a->h2, p.ln2_w, p.ln2_b, p.ln_eps, a->n2, a->rstd2);
  else a->h2.relu_();
  for (int64_t j = 0; j < p.k; ++j) Linear(Block(a->y, j, o), Block(a->h2, j, h), p.w3[j], p.b3[j]);
}

void HeadsBackward(const HeadsParams& p, const at::Tensor& x, const at::Tensor& dy, HeadsActs* a,
                   const HeadsParams* g, at::Tensor dx, int64_t dx_col0) {
  const int64_t h = p.w2.size(1), o = p.w3.size(1);
  // Layer 3 (linear output), then the ReLU of layer 2.
  for (int64_t j = 0; j < p.k; ++j) {
    at::Tensor dy_j = Block(dy, j, o), dh2_j = Block(a->dh2, j, h);
    if (g) Gemm(g->w3[j], dy_j.t(), Block(a->h2, j, h), 0.0f);
    Gemm(dh2_j, dy_j, p.w3[j], 0.0f);
  }
  if (g) {
    at::Tensor gb = g->b3.view({-1});
    at::sum_out(gb, dy, {0});
  }
  if (p.layernorm())
    HeadsLayerNormReluBackward(a->dh2, a->h2, a->n2, a->rstd2, p.ln2_w, g ? g->ln2_w : at::Tensor(),
                               g ? g->ln2_b : at::Tensor());
  else at::threshold_backward_out(a->dh2, a->dh2, a->h2, 0);
  // Layer 2, then the ReLU of layer 1.
  for (int64_t j = 0; j < p.k; ++j) {
    at::Tensor dh2_j = Block(a->dh2, j, h), dh1_j = Block(a->dh1, j, h);
    if (g) Gemm(g->w2[j], dh2_j.t(), Block(a->h1, j, h), 0.0f);
    Gemm(dh1_j, dh2_j, p.w2[j], 0.0f);
  }
  if (g) {
    at::Tensor gb = g->b2.view({-1});
    at::sum_out(gb, a->dh2, {0});
  }
  if (p.layernorm())
    HeadsLayerNormReluBackward(a->dh1, a->h1, a->n1, a->rstd1, p.ln1_w, g ? g->ln1_w : at::Tensor(),
                               g ? g->ln1_b : at::Tensor());
  else at::threshold_backward_out(a->dh1, a->dh1, a->h1, 0);
  // Layer 1: one GEMM over the stacked heads for the weights, and one for the input (summing the heads).
  if (g) {
    at::Tensor gb = g->b1;
    Gemm(g->w1, a->dh1.t(), x, 0.0f);
    at::sum_out(gb, a->dh1, {0});
  }
  if (dx.defined()) Gemm(dx, a->dh1, p.w1.narrow(1, dx_col0, dx.size(1)), 0.0f);
}

}  // namespace methods::rl
