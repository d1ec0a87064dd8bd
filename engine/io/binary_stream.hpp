#pragma once
// A minimal binary archive for checkpoints: values of standard-layout types (numbers, Eigen
// fixed-size vectors, plain structs of them) are copied bytewise, so a state read back is bit for
// bit the state written; containers carry their length. Reading past the end throws.
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace sph::engine::io {

template <class T>
struct owns_memory : std::false_type {};  // the library types with pointers inside
template <class... A>
struct owns_memory<std::basic_string<A...>> : std::true_type {};
template <class... A>
struct owns_memory<std::vector<A...>> : std::true_type {};
template <class A>
struct owns_memory<std::optional<A>> : std::true_type {};
template <class A, class B>
struct owns_memory<std::pair<A, B>> : std::true_type {};

// Copied bytewise: standard-layout values with no pointer and none of the library types above
// (the probes' row structs of doubles and Eigen vectors, enums, std::array of numbers).
template <class T>
concept Bytewise = std::is_standard_layout_v<T> && !std::is_pointer_v<T> && !owns_memory<T>::value;

class BinaryWriter {
 public:
  template <Bytewise T>
  void put(const T& value) {
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  template <class T>
  void put(const std::vector<T>& values) {
    put<std::uint64_t>(values.size());
    if constexpr (Bytewise<T> && !std::is_same_v<T, bool>)
      bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
    else
      for (const auto& v : values) put(v);
  }
  void put(const std::string& text) {
    put<std::uint64_t>(text.size());
    bytes_.append(text);
  }
  template <class T>
  void put(const std::optional<T>& value) {
    put<std::uint8_t>(value.has_value());
    if (value) put(*value);
  }
  template <class A, class B>
  void put(const std::pair<A, B>& value) {
    put(value.first), put(value.second);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class BinaryReader {
 public:
  explicit BinaryReader(std::string bytes) : bytes_(std::move(bytes)) {}
  // Overloads mirror BinaryWriter::put, so the more specialised one wins in both.
  template <Bytewise T>
  void get(T& value) {
    take(&value, sizeof(T));
  }
  template <class T>
  void get(std::vector<T>& values) {
    std::uint64_t n = 0;
    get(n);
    if (n > bytes_.size()) throw std::runtime_error("checkpoint is corrupt (a length past its end)");
    values.resize(n);
    if constexpr (Bytewise<T> && !std::is_same_v<T, bool>)
      take(values.data(), n * sizeof(T));
    else
      for (auto& v : values) get(v);
  }
  void get(std::string& text) {
    std::uint64_t n = 0;
    get(n);
    if (n > bytes_.size() - position_) throw std::runtime_error("checkpoint is truncated");
    text = bytes_.substr(position_, n);
    position_ += n;
  }
  template <class T>
  void get(std::optional<T>& value) {
    std::uint8_t present = 0;
    get(present);
    value.reset();
    if (present) {
      T v{};
      get(v);
      value = v;
    }
  }
  template <class A, class B>
  void get(std::pair<A, B>& value) {
    get(value.first), get(value.second);
  }
  bool at_end() const { return position_ == bytes_.size(); }

 private:
  void take(void* out, std::size_t n) {
    if (n > bytes_.size() - position_) throw std::runtime_error("checkpoint is truncated");
    std::memcpy(out, bytes_.data() + position_, n);
    position_ += n;
  }
  std::string bytes_;
  std::size_t position_ = 0;
};

}  // namespace sph::engine::io
