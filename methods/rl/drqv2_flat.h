// Flat parameter storage for the DrQ-v2 MLPs (actor, critic, target critic): a module's parameters become views
// into one contiguous float buffer, with a gradient buffer of the same layout, so Adam, Polyak averaging and the
// gradient norm are a few whole-buffer operations instead of a few per parameter tensor, and layers of the two
// critic heads that sit side by side form one [2 x out, in] block. Internal to methods/rl (used by drqv2.cc and
// its tests); it carries ATen types, so it is not a public header.
#pragma once

#include <ATen/core/Tensor.h>
#include <torch/optim/adam.h>

#include <cstdint>
#include <vector>

namespace methods::rl {

class FlatParams {
 public:
  // Copies `params` (in this layout order) into one buffer and makes each of them a view of it, without
  // requires_grad (the update computes its gradients by hand). All must be float tensors on one device.
  explicit FlatParams(std::vector<at::Tensor> params);
  FlatParams(const FlatParams&) = delete;
  FlatParams& operator=(const FlatParams&) = delete;

  // After something replaced the parameters' storage (torch's Module::load does), copies their values back into
  // the buffer and makes them views again. Throws std::logic_error when a shape no longer matches the layout.
  void Rebind();

  // The parameter values and their gradients, [numel] each.
  const at::Tensor& data() const { return data_; }
  const at::Tensor& grad() const { return grad_; }
  // Parameters [first, first + count) of `buffer` (data(), grad() or any buffer of this layout), as one tensor of
  // `sizes`; they must be adjacent in the layout and `sizes` must hold exactly their elements.
  at::Tensor Span(const at::Tensor& buffer, size_t first, size_t count, at::IntArrayRef sizes) const;
  // Parameter `i` of `buffer`, with that parameter's shape.
  at::Tensor View(const at::Tensor& buffer, size_t i) const;
  // The layout index of `param` (the same tensor object, e.g. from Module::parameters()); throws if absent.
  size_t IndexOf(const at::Tensor& param) const;
  size_t size() const { return params_.size(); }

 private:
  std::vector<at::Tensor> params_;  // the module's parameter handles, layout order
  std::vector<int64_t> offsets_;    // element offset of each parameter in the buffers
  at::Tensor data_, grad_;
};

// Adam over a FlatParams buffer with torch::optim::Adam's update term by term, in float as torch's float kernels
// compute it (m = b1 m + (1 - b1) g; v = b2 v + (1 - b2) g^2; p -= lr / (1 - b1^t) * m / (sqrt(v) / sqrt(1 - b2^t)
// + eps)), defaults b1 0.9, b2 0.999, eps 1e-8, no weight decay; results agree with torch's to float rounding.
// m and v share the parameters' layout.
class FlatAdam {
 public:
  FlatAdam(FlatParams* params, double lr);
  FlatAdam(const FlatAdam&) = delete;
  FlatAdam& operator=(const FlatAdam&) = delete;

  // One step from params->grad(); returns that gradient's L2 norm (computed in the same pass). On the CPU one
  // fused loop; elsewhere torch's kernels.
  double Step();
  int64_t steps() const { return step_; }

  // Checkpoints keep torch::optim::Adam's format: `opt` is an Adam over the same parameter tensors (in its own
  // order, e.g. Module::parameters()). Export writes this state into opt->state() (nothing before the first step,
  // as torch's Adam); Import reads it back (an empty state means a fresh optimizer). Import throws
  // std::runtime_error when the steps differ between parameters or a moment has the wrong shape.
  void ExportState(torch::optim::Adam* opt) const;
  void ImportState(const torch::optim::Adam& opt);

 private:
  double StepWithTorchOps();  // any device

  FlatParams* params_;
  double lr_, beta1_ = 0.9, beta2_ = 0.999, eps_ = 1e-8;
  int64_t step_ = 0;
  at::Tensor exp_avg_, exp_avg_sq_;  // [numel] each
};

// Polyak averaging dst <- (1 - tau) dst + tau src over two FlatParams of the same layout (the target critic).
void PolyakUpdate(const FlatParams& src, FlatParams* dst, double tau);

}  // namespace methods::rl
