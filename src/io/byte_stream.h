// Plain values to bytes and back, for a result that crosses from a reader's child process
// (src/io/reader_process.h) to vcrf: same program, same machine, so no byte order or versioning.
// What comes back is still checked by its reader (counts against the bytes left, the end reached).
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
template <class T>
struct is_vector : std::false_type {};
template <class E, class A>
struct is_vector<std::vector<E, A>> : std::true_type {};
/// Copied as its bytes: trivially copyable, not a pointer (an address means nothing in another
/// process), not bool or an enum (a byte read back need not be one of their values).
/// The fewest bytes an element that is not plain takes: a matrix its scalars, a string or a vector
/// its count.
template <class E>
constexpr std::size_t least_bytes() {
  if constexpr (fixed_matrix<E>::value) return sizeof(typename E::Scalar) * E::SizeAtCompileTime;
  else return sizeof(std::size_t);
}
template <class T>
constexpr bool kPlain = std::is_trivially_copyable_v<T> && !std::is_pointer_v<T> && !std::is_same_v<T, bool> &&
                        !std::is_enum_v<T>;
}  // namespace byte_stream_detail

class ByteWriter {
 public:
  template <class T>
  void put(const T& value) {
    using namespace byte_stream_detail;
    if constexpr (fixed_matrix<T>::value) {  // its scalars, through data(): Eigen types are not trivially copyable
      bytes_.append(reinterpret_cast<const char*>(value.data()), sizeof(typename T::Scalar) * value.size());
    } else {
      static_assert(kPlain<T>, "not a plain value");
      bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
    }
  }
  void put(const char*) = delete;  // a string literal: say std::string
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

/// Reads what a ByteWriter wrote, in the same order; a count beyond the bytes left throws
/// std::runtime_error before anything is allocated for it.
class ByteReader {
 public:
  explicit ByteReader(const std::string& bytes) : bytes_(bytes) {}
  ByteReader(std::string&&) = delete;  // it would read a destroyed string

  template <class T>
  T get() {
    using namespace byte_stream_detail;
    T value;
    if constexpr (std::is_same_v<T, std::string>) {
      const auto n = get<std::size_t>();
      value.assign(take(n), n);
    } else if constexpr (is_vector<T>::value) {
      using E = typename T::value_type;
      const auto n = get<std::size_t>();
      if constexpr (kPlain<E>) {
        if (n > left() / sizeof(E)) throw std::runtime_error("a reader's answer is cut short");
        value.resize(n);
        if (n > 0) std::memcpy(static_cast<void*>(value.data()), take(n * sizeof(E)), n * sizeof(E));
      } else {
        if (n > left() / least_bytes<E>()) throw std::runtime_error("a reader's answer is cut short");
        value.reserve(n);
        for (std::size_t k = 0; k < n; ++k) value.push_back(get<E>());
      }
    } else if constexpr (fixed_matrix<T>::value) {
      const std::size_t bytes = sizeof(typename T::Scalar) * static_cast<std::size_t>(value.size());
      std::memcpy(value.data(), take(bytes), bytes);
    } else {
      static_assert(kPlain<T>, "not a plain value");
      std::memcpy(&value, take(sizeof value), sizeof value);
    }
    return value;
  }

  /// True once every byte has been read: a reader that expects no more checks it.
  [[nodiscard]] bool at_end() const { return at_ == bytes_.size(); }

 private:
  std::size_t left() const { return bytes_.size() - at_; }
  const char* take(std::size_t n) {
    if (n > left()) throw std::runtime_error("a reader's answer is cut short");
    const char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }

  const std::string& bytes_;
  std::size_t at_ = 0;
};

}  // namespace vcrf
