// Plain values to bytes and back, for a result that crosses from a reader's child process
// (src/io/reader_process.h) to vcrf: same program, same machine, so no byte order or versioning.
#pragma once

#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

namespace vcrf {

namespace byte_stream_detail {
template <class T>
struct fixed_matrix : std::false_type {};
template <class S, int R, int C, int O, int MR, int MC>
struct fixed_matrix<Eigen::Matrix<S, R, C, O, MR, MC>> : std::bool_constant<(R > 0 && C > 0 && std::is_arithmetic_v<S>)> {};
/// Copied as its bytes: trivially copyable, or a fixed-size Eigen matrix (a plain array of scalars).
template <class T>
constexpr bool kPlain = std::is_trivially_copyable_v<T> || fixed_matrix<T>::value;
}  // namespace byte_stream_detail

class ByteWriter {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(byte_stream_detail::kPlain<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  void put(const std::string& s) {
    put(s.size());
    bytes_.append(s);
  }
  template <class T>
  void put(const std::vector<T>& values) {
    put(values.size());
    if constexpr (byte_stream_detail::kPlain<T>) {
      if (!values.empty()) bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
    } else {
      for (const T& v : values) put(v);
    }
  }
  [[nodiscard]] std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

/// Reads what a ByteWriter wrote, in the same order; a short buffer throws std::runtime_error.
class ByteReader {
 public:
  explicit ByteReader(const std::string& bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    T value;
    if constexpr (std::is_same_v<T, std::string>) {
      const auto n = get<std::size_t>();
      value.assign(take(n), n);
    } else if constexpr (is_vector<T>::value) {
      using E = typename T::value_type;
      const auto n = get<std::size_t>();
      if constexpr (byte_stream_detail::kPlain<E>) {
        if (n > (bytes_.size() - at_) / sizeof(E)) throw std::runtime_error("a reader's answer is cut short");
        value.resize(n);
        if (n > 0) std::memcpy(static_cast<void*>(value.data()), take(n * sizeof(E)), n * sizeof(E));
      } else {
        value.reserve(n);
        for (std::size_t k = 0; k < n; ++k) value.push_back(get<E>());
      }
    } else {
      static_assert(byte_stream_detail::kPlain<T>);
      std::memcpy(static_cast<void*>(&value), take(sizeof value), sizeof value);
    }
    return value;
  }

 private:
  template <class T>
  struct is_vector : std::false_type {};
  template <class E, class A>
  struct is_vector<std::vector<E, A>> : std::true_type {};

  const char* take(std::size_t n) {
    if (n > bytes_.size() - at_) throw std::runtime_error("a reader's answer is cut short");
    const char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }

  const std::string& bytes_;
  std::size_t at_ = 0;
};

}  // namespace vcrf
