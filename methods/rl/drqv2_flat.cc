#include "methods/rl/drqv2_flat.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace methods::rl {

FlatParams::FlatParams(std::vector<at::Tensor> params) : params_(std::move(params)) {
  if (params_.empty()) throw std::logic_error("FlatParams: no parameters");
  int64_t n = 0;
  for (const at::Tensor& p : params_) {
    if (p.scalar_type() != at::kFloat || p.device() != params_[0].device())
      throw std::logic_error("FlatParams: parameters must be float tensors on one device");
    offsets_.push_back(n);
    n += p.numel();
  }
  data_ = at::empty({n}, params_[0].options().requires_grad(false));
  grad_ = at::zeros({n}, data_.options());
  Rebind();
}

void FlatParams::Rebind() {
  torch::NoGradGuard no_grad;
  for (size_t i = 0; i < params_.size(); ++i) {
    at::Tensor& p = params_[i];
    const int64_t end = i + 1 < params_.size() ? offsets_[i + 1] : data_.numel();
    if (p.numel() != end - offsets_[i])
      throw std::logic_error(fmt::format("FlatParams: parameter {} has {} elements, the layout holds {}", i,
                                         p.numel(), end - offsets_[i]));
    at::Tensor view = View(data_, i);
    if (!p.is_same(view) && p.data_ptr() != view.data_ptr()) view.copy_(p);
    p.set_requires_grad(false);
    p.set_data(view);
  }
}

at::Tensor FlatParams::Span(const at::Tensor& buffer, size_t first, size_t count, at::IntArrayRef sizes) const {
  if (first + count > params_.size() || count == 0)
    throw std::logic_error(fmt::format("FlatParams: span [{}, {}) outside {} parameters", first, first + count,
                                       params_.size()));
  const int64_t end = first + count < params_.size() ? offsets_[first + count] : data_.numel();
  return buffer.narrow(0, offsets_[first], end - offsets_[first]).view(sizes);
}

at::Tensor FlatParams::View(const at::Tensor& buffer, size_t i) const {
  return Span(buffer, i, 1, params_[i].sizes());
}

size_t FlatParams::IndexOf(const at::Tensor& param) const {
  for (size_t i = 0; i < params_.size(); ++i)
    if (params_[i].unsafeGetTensorImpl() == param.unsafeGetTensorImpl()) return i;
  throw std::logic_error("FlatParams: the tensor is not one of these parameters");
}

FlatAdam::FlatAdam(FlatParams* params, double lr) : params_(params), lr_(lr) {
  exp_avg_ = at::zeros_like(params->data());
  exp_avg_sq_ = at::zeros_like(params->data());
}

namespace {

// Adam's update in one pass over n elements (torch's terms and order, in float as torch's float kernels compute
// them: m = m b1 + (1 - b1) g; v = v b2 + ((1 - b2) g) g; p = p + (-step_size m) / (sqrt(v) / sqrt(bc2) + eps)),
// returning sum(g^2). Cloned for AVX-512 and AVX2 (+FMA) CPUs; the build's baseline ISA otherwise.
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
double AdamKernel(int64_t n, const float* __restrict g, float* __restrict m, float* __restrict v,
                  float* __restrict p, float b1, float c1, float b2, float c2, float sqrt_bc2, float eps,
                  float neg_step) {
  constexpr int64_t kLanes = 16;
  double acc[kLanes] = {};  // per-lane sums of g^2, so the loop vectorizes without reassociating one sum
  auto element = [&](int64_t i) {
    const float gi = g[i];
    m[i] = m[i] * b1 + c1 * gi;
    v[i] = v[i] * b2 + (c2 * gi) * gi;
    p[i] = p[i] + (neg_step * m[i]) / (std::sqrt(v[i]) / sqrt_bc2 + eps);
    return static_cast<double>(gi) * gi;
  };
  int64_t i = 0;
  for (; i + kLanes <= n; i += kLanes)
    for (int64_t j = 0; j < kLanes; ++j) acc[j] += element(i + j);
  for (; i < n; ++i) acc[0] += element(i);
  double sq = 0;
  for (double a : acc) sq += a;
  return sq;
}

}  // namespace

double FlatAdam::Step() {
  const at::Tensor& g = params_->grad();
  if (!g.is_cpu()) return StepWithTorchOps();
  ++step_;
  const double bias_correction1 = 1 - std::pow(beta1_, static_cast<double>(step_));
  const double bias_correction2 = 1 - std::pow(beta2_, static_cast<double>(step_));
  const double sq = AdamKernel(g.numel(), g.data_ptr<float>(), exp_avg_.data_ptr<float>(),
                               exp_avg_sq_.data_ptr<float>(), params_->data().data_ptr<float>(),
                               static_cast<float>(beta1_), static_cast<float>(1 - beta1_), static_cast<float>(beta2_),
                               static_cast<float>(1 - beta2_), static_cast<float>(std::sqrt(bias_correction2)),
                               static_cast<float>(eps_), static_cast<float>(-lr_ / bias_correction1));
  return std::sqrt(sq);
}

// The same step as torch::optim::Adam's sequence of whole-buffer kernels (any device).
double FlatAdam::StepWithTorchOps() {
  torch::NoGradGuard no_grad;
  ++step_;
  const double bias_correction1 = 1 - std::pow(beta1_, static_cast<double>(step_));
  const double bias_correction2 = 1 - std::pow(beta2_, static_cast<double>(step_));
  const at::Tensor& g = params_->grad();
  const double norm = g.norm().item<double>();
  exp_avg_.mul_(beta1_).add_(g, 1 - beta1_);
  exp_avg_sq_.mul_(beta2_).addcmul_(g, g, 1 - beta2_);
  at::Tensor denom = exp_avg_sq_.sqrt();
  denom.div_(std::sqrt(bias_correction2)).add_(eps_);
  at::Tensor p = params_->data();
  p.addcdiv_(exp_avg_, denom, -lr_ / bias_correction1);
  return norm;
}

namespace {
// target = target (1 - tau) + tau src in one pass (the order of torch's mul_ then add_(src, tau)).
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
void PolyakKernel(int64_t n, const float* __restrict src, float* __restrict dst, float keep, float tau) {
  for (int64_t i = 0; i < n; ++i) dst[i] = dst[i] * keep + tau * src[i];
}
}  // namespace

void PolyakUpdate(const FlatParams& src, FlatParams* dst, double tau) {
  const at::Tensor &s = src.data(), &d = dst->data();
  if (!s.sizes().equals(d.sizes())) throw std::logic_error("PolyakUpdate: the two buffers differ in size");
  if (s.is_cpu()) {
    PolyakKernel(s.numel(), s.data_ptr<float>(), d.data_ptr<float>(), static_cast<float>(1.0 - tau),
                 static_cast<float>(tau));
    return;
  }
  torch::NoGradGuard no_grad;
  at::Tensor t = d;
  t.mul_(1.0 - tau).add_(s, tau);
}

namespace {
std::string StateKey(const at::Tensor& p) { return c10::guts::to_string(p.unsafeGetTensorImpl()); }
}  // namespace

void FlatAdam::ExportState(torch::optim::Adam* opt) const {
  opt->state().clear();
  if (step_ == 0) return;
  for (const at::Tensor& p : opt->param_groups().at(0).params()) {
    const size_t i = params_->IndexOf(p);
    auto s = std::make_unique<torch::optim::AdamParamState>();
    s->step(step_);
    s->exp_avg(params_->View(exp_avg_, i));
    s->exp_avg_sq(params_->View(exp_avg_sq_, i));
    opt->state()[StateKey(p)] = std::move(s);
  }
}

void FlatAdam::ImportState(const torch::optim::Adam& opt) {
  torch::NoGradGuard no_grad;
  exp_avg_.zero_();
  exp_avg_sq_.zero_();
  step_ = 0;
  bool first = true;
  size_t found = 0;
  const auto& params = opt.param_groups().at(0).params();
  for (const at::Tensor& p : params) {
    auto it = opt.state().find(StateKey(p));
    if (it == opt.state().end()) continue;
    ++found;
    const auto& s = static_cast<const torch::optim::AdamParamState&>(*it->second);
    if (!first && s.step() != step_)
      throw std::runtime_error(fmt::format("Adam state: steps differ between parameters ({} and {})", step_, s.step()));
    first = false;
    step_ = s.step();
    const size_t i = params_->IndexOf(p);
    if (!s.exp_avg().sizes().equals(p.sizes()) || !s.exp_avg_sq().sizes().equals(p.sizes()))
      throw std::runtime_error("Adam state: a moment's shape differs from its parameter's");
    params_->View(exp_avg_, i).copy_(s.exp_avg());
    params_->View(exp_avg_sq_, i).copy_(s.exp_avg_sq());
  }
  if (found != 0 && found != params.size())
    throw std::runtime_error(fmt::format("Adam state: {} of {} parameters have a state", found, params.size()));
}

}  // namespace methods::rl
