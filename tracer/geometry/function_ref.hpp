#pragma once
// A non-owning reference to a callable: one pointer to the object and one to a trampoline.
// Cheaper than std::function on hot paths (no allocation, no type-erased copy); the callable
// must outlive the call it is passed to, which holds for a lambda written at the call site.
#include <memory>
#include <type_traits>
#include <utility>

namespace pov::trace {

template <class Sig>
class FunctionRef;

template <class R, class... A>
class FunctionRef<R(A...)> {
public:
    template <class F, class = std::enable_if_t<!std::is_same_v<std::decay_t<F>, FunctionRef>>>
    FunctionRef(F&& f)  // NOLINT: implicit on purpose, like std::function
        : obj_(const_cast<void*>(static_cast<const void*>(std::addressof(f)))),
          call_([](void* o, A... a) -> R {
              return (*static_cast<std::remove_reference_t<F>*>(o))(std::forward<A>(a)...);
          }) {}

    R operator()(A... a) const { return call_(obj_, std::forward<A>(a)...); }

private:
    void* obj_;
    R (*call_)(void*, A...);
};

}  // namespace pov::trace
