#include "wire.hpp"

#include "modopt/search/results_row.hpp"

#include <cstring>
#include <stdexcept>

namespace modopt::distributed {
namespace {

class Packer {
 public:
  Packer& u64(std::uint64_t x) { return raw(&x, sizeof x); }
  Packer& f64(double x) { return raw(&x, sizeof x); }
  Packer& text(const std::string& s) {
    u64(s.size());
    return raw(s.data(), s.size());
  }
  Packer& raw(const void* p, std::size_t n) {
    bytes_.append(static_cast<const char*>(p), n);
    return *this;
  }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class Unpacker {
 public:
  explicit Unpacker(const std::string& bytes) : bytes_(bytes) {}
  std::uint64_t u64() {
    std::uint64_t x;
    raw(&x, sizeof x);
    return x;
  }
  double f64() {
    double x;
    raw(&x, sizeof x);
    return x;
  }
  std::string text() {
    const std::uint64_t n = u64();
    need(n);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  // An item count, refused when the bytes left cannot hold that many items of at least
  // `min_item_bytes` each (so a corrupt count is a message error, not an allocation of 2^64).
  std::uint64_t count(std::size_t min_item_bytes) {
    const std::uint64_t n = u64();
    if (n > (bytes_.size() - at_) / min_item_bytes)
      throw std::runtime_error("malformed message: a count of " + std::to_string(n) + " items of at least " +
                               std::to_string(min_item_bytes) + " bytes with " + std::to_string(bytes_.size() - at_) +
                               " bytes left");
    return n;
  }
  void raw(void* p, std::size_t n) {
    need(n);
    std::memcpy(p, bytes_.data() + at_, n);
    at_ += n;
  }
  void end() const {
    if (at_ != bytes_.size())
      throw std::runtime_error("malformed message: " + std::to_string(bytes_.size() - at_) + " trailing bytes");
  }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_)
      throw std::runtime_error("malformed message: cut short (" + std::to_string(n) + " bytes needed, " +
                               std::to_string(bytes_.size() - at_) + " left)");
  }
  const std::string& bytes_;
  std::size_t at_ = 0;
};

}  // namespace

std::string encode(const Hello& m) {
  return Packer()
      .u64(m.ok)
      .u64(static_cast<std::uint64_t>(m.threads))
      .u64(static_cast<std::uint64_t>(m.batch))
      .text(m.text)
      .take();
}

Hello decode_hello(const std::string& bytes) {
  Unpacker in(bytes);
  Hello m;
  m.ok = in.u64() != 0;
  m.threads = static_cast<int>(in.u64());
  m.batch = static_cast<int>(in.u64());
  m.text = in.text();
  in.end();
  return m;
}

std::string encode(const Grant& m) {
  Packer out;
  out.u64(m.batch)
      .u64(m.skip_singular)
      .u64(m.bounded)
      .u64(m.lockstep)
      .f64(m.bound)
      .f64(m.incumbent)
      .u64(m.items.size());
  for (const auto& item : m.items) out.u64(item.position).text(modopt::to_string(item.config));
  return out.take();
}

Grant decode_grant(const std::string& bytes) {
  Unpacker in(bytes);
  Grant m;
  m.batch = in.u64();
  m.skip_singular = in.u64() != 0;
  m.bounded = in.u64() != 0;
  m.lockstep = in.u64() != 0;
  m.bound = in.f64();
  m.incumbent = in.f64();
  m.items.resize(in.count(2 * sizeof(std::uint64_t)));  // a position and a text length each
  for (auto& item : m.items) {
    item.position = in.u64();
    const std::string bits = in.text();
    item.config = parse_config(bits, static_cast<int>(bits.size()));
  }
  in.end();
  return m;
}

std::string encode(const Rows& m) {
  Packer out;
  out.u64(m.batch).u64(m.with_curves).u64(m.items.size());
  for (const auto& item : m.items) {
    out.u64(item.position).text(search::format_row(item.row));
    if (!m.with_curves) continue;
    out.f64(item.eval.step).u64(item.eval.curve.size());
    out.raw(item.eval.curve.data(), item.eval.curve.size() * sizeof(double));
  }
  return out.take();
}

Rows decode_rows(const std::string& bytes) {
  Unpacker in(bytes);
  Rows m;
  m.batch = in.u64();
  m.with_curves = in.u64() != 0;
  m.items.resize(in.count(2 * sizeof(std::uint64_t)));
  for (auto& item : m.items) {
    item.position = in.u64();
    try {
      item.row = search::parse_row(in.text());
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(std::string("malformed message: ") + e.what());
    }
    if (!m.with_curves) continue;
    item.eval.step = in.f64();
    const std::uint64_t n = in.count(sizeof(double));
    item.eval.curve.resize(n);
    in.raw(item.eval.curve.data(), n * sizeof(double));
  }
  in.end();
  return m;
}

std::string encode(const ItemError& m) { return Packer().u64(m.batch).u64(m.position).text(m.message).take(); }

ItemError decode_error(const std::string& bytes) {
  Unpacker in(bytes);
  ItemError m;
  m.batch = in.u64();
  m.position = in.u64();
  m.message = in.text();
  in.end();
  return m;
}

}  // namespace modopt::distributed
