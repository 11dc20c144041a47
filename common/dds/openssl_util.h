#pragma once
/// @file What the OpenSSL users (security files, `tcap security init`) share: unique_ptr
/// for OpenSSL objects (OpenSslPtr<X509, X509_free> frees with the object's own free
/// function on every exit path) and OpenSSL's queued error text for messages.

#include <openssl/err.h>

#include <memory>
#include <string>

namespace tcap::dds {

/// A deleter calling OpenSSL's free function `F`.
template <auto F>
struct OpenSslFree {
  /// Frees `p` (OpenSSL's free functions accept null).
  template <typename T>
  void operator()(T* p) const {
    F(p);
  }
};

/// Owns an OpenSSL object of type T, freed with `F`.
template <typename T, auto F>
using OpenSslPtr = std::unique_ptr<T, OpenSslFree<F>>;

/// OpenSSL's queued errors as one line (the queue is emptied), "no detail" when none.
inline std::string OpenSslErrors() {
  std::string text;
  while (const unsigned long e = ERR_get_error()) {
    char buffer[256];
    ERR_error_string_n(e, buffer, sizeof(buffer));
    text += (text.empty() ? "" : "; ") + std::string(buffer);
  }
  return text.empty() ? "no detail" : text;
}

}  // namespace tcap::dds
