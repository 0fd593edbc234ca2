// A non-owning reference to a callable: an object pointer and a plain function pointer that calls it.
// The hot loops' costs pass through it (one indirect call an evaluation, no allocation, no type
// erasure into a heap object as std::function does for lambdas capturing more than two references).
// It does not extend the callable's life: bind it to a named callable, or pass a temporary only as a
// function argument (the temporary lives until the call returns).
#pragma once

#include <memory>
#include <type_traits>
#include <utility>

namespace vcrf {

template <class Signature>
class FunctionRef;

template <class R, class... Args>
class FunctionRef<R(Args...)> {
 public:
  /// An empty reference (false in a test; calling it is undefined).
  FunctionRef() noexcept = default;

  template <class F, class = std::enable_if_t<!std::is_same_v<std::remove_cvref_t<F>, FunctionRef> &&
                                              std::is_invocable_r_v<R, F&, Args...>>>
  FunctionRef(F&& f) noexcept  // NOLINT: implicit, as std::function's
      : object_(const_cast<void*>(static_cast<const void*>(std::addressof(f)))),
        call_([](void* object, Args... args) -> R {
          return (*static_cast<std::remove_reference_t<F>*>(object))(std::forward<Args>(args)...);
        }) {}

  R operator()(Args... args) const { return call_(object_, std::forward<Args>(args)...); }
  explicit operator bool() const noexcept { return call_ != nullptr; }

 private:
  void* object_ = nullptr;
  R (*call_)(void*, Args...) = nullptr;
};

}  // namespace vcrf
