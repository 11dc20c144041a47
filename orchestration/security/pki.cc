#include "orchestration/security/pki.h"

#include <openssl/bn.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509v3.h>

#include <stdexcept>

namespace tcap::security {
namespace {

using BioPtr = dds::OpenSslPtr<BIO, BIO_free>;

[[noreturn]] void Fail(const std::string& step) {
  throw std::runtime_error("tcap security: " + step + " failed: " + dds::OpenSslErrors());
}

void Require(bool ok, const std::string& step) {
  if (!ok) Fail(step);
}

dds::OpenSslPtr<EVP_PKEY, EVP_PKEY_free> NewKey() {
  dds::OpenSslPtr<EVP_PKEY, EVP_PKEY_free> key(EVP_EC_gen("P-256"));
  Require(key != nullptr, "EC P-256 key generation");
  return key;
}

void AddNameEntry(X509_NAME* name, const char* field, const std::string& value) {
  Require(X509_NAME_add_entry_by_txt(name, field, MBSTRING_UTF8, reinterpret_cast<const unsigned char*>(value.c_str()),
                                     -1, -1, 0) == 1,
          std::string("subject ") + field);
}

void AddExtension(X509* issuer, X509* certificate, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer, certificate, nullptr, nullptr, 0);
  dds::OpenSslPtr<X509_EXTENSION, X509_EXTENSION_free> ext(X509V3_EXT_conf_nid(nullptr, &ctx, nid, value));
  Require(ext && X509_add_ext(certificate, ext.get(), -1) == 1, std::string("certificate extension ") + value);
}

// A certificate for `subject_key` named CN=`common_name`, O=organisation, with a random
// serial number and the options' validity; signed later by the caller.
dds::OpenSslPtr<X509, X509_free> NewCertificate(EVP_PKEY* subject_key, const std::string& common_name,
                                                const PkiOptions& options) {
  dds::OpenSslPtr<X509, X509_free> x(X509_new());
  Require(x && X509_set_version(x.get(), 2) == 1, "X509_new");
  dds::OpenSslPtr<BIGNUM, BN_free> serial(BN_new());
  Require(serial && BN_rand(serial.get(), 64, BN_RAND_TOP_ANY, BN_RAND_BOTTOM_ANY) == 1 &&
              BN_to_ASN1_INTEGER(serial.get(), X509_get_serialNumber(x.get())) != nullptr,
          "certificate serial number");
  Require(X509_gmtime_adj(X509_getm_notBefore(x.get()), -3600) != nullptr &&
              X509_gmtime_adj(X509_getm_notAfter(x.get()), static_cast<long>(options.valid_days) * 86400) != nullptr,
          "certificate validity");
  Require(X509_set_pubkey(x.get(), subject_key) == 1, "certificate public key");
  X509_NAME* name = X509_get_subject_name(x.get());
  AddNameEntry(name, "CN", common_name);
  AddNameEntry(name, "O", options.organisation);
  return x;
}

}  // namespace

void PkiOptions::Validate() const {
  if (valid_days < 1) throw std::invalid_argument("PkiOptions::valid_days must be >= 1");
  if (organisation.empty() || organisation.find_first_of(",/|=+;\"\\<>") != std::string::npos)
    throw std::invalid_argument("PkiOptions::organisation must be non-empty without , / | = + ; \" \\ < >");
}

std::string SubjectName(const std::string& node, const PkiOptions& options) {
  return "CN=" + node + ",O=" + options.organisation;
}

KeyAndCertificate MakeAuthority(const std::string& common_name, const PkiOptions& options) {
  options.Validate();
  KeyAndCertificate ca{NewKey(), nullptr};
  ca.certificate = NewCertificate(ca.key.get(), common_name, options);
  X509* x = ca.certificate.get();
  Require(X509_set_issuer_name(x, X509_get_subject_name(x)) == 1, "CA issuer name");
  AddExtension(x, x, NID_basic_constraints, "critical,CA:TRUE");
  // digitalSignature: the CA signs the governance and permissions documents itself.
  AddExtension(x, x, NID_key_usage, "critical,keyCertSign,cRLSign,digitalSignature");
  AddExtension(x, x, NID_subject_key_identifier, "hash");
  Require(X509_sign(x, ca.key.get(), EVP_sha256()) > 0, "CA self-signature");
  return ca;
}

KeyAndCertificate MakeIdentity(const KeyAndCertificate& ca, const std::string& node, const PkiOptions& options) {
  options.Validate();
  KeyAndCertificate id{NewKey(), nullptr};
  id.certificate = NewCertificate(id.key.get(), node, options);
  X509* x = id.certificate.get();
  Require(X509_set_issuer_name(x, X509_get_subject_name(ca.certificate.get())) == 1, "identity issuer name");
  AddExtension(ca.certificate.get(), x, NID_basic_constraints, "critical,CA:FALSE");
  AddExtension(ca.certificate.get(), x, NID_key_usage, "critical,digitalSignature,keyAgreement");
  AddExtension(ca.certificate.get(), x, NID_authority_key_identifier, "keyid");
  Require(X509_sign(x, ca.key.get(), EVP_sha256()) > 0, "identity signature by the CA");
  return id;
}

std::string CertificatePem(const X509& certificate) {
  BioPtr out(BIO_new(BIO_s_mem()));
  Require(out && PEM_write_bio_X509(out.get(), &certificate) == 1, "PEM_write_bio_X509");
  char* data = nullptr;
  const long size = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<size_t>(size));
}

std::string PrivateKeyPem(const EVP_PKEY& key) {
  BioPtr out(BIO_new(BIO_s_mem()));
  Require(out && PEM_write_bio_PrivateKey(out.get(), &key, nullptr, nullptr, 0, nullptr, nullptr) == 1,
          "PEM_write_bio_PrivateKey");
  char* data = nullptr;
  const long size = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<size_t>(size));
}

std::string SignSmime(const std::string& text, const KeyAndCertificate& signer) {
  constexpr int kFlags = PKCS7_TEXT | PKCS7_DETACHED;
  BioPtr to_sign(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  dds::OpenSslPtr<PKCS7, PKCS7_free> p7(
      PKCS7_sign(signer.certificate.get(), signer.key.get(), nullptr, to_sign.get(), kFlags));
  Require(p7 != nullptr, "PKCS7_sign");
  // A detached signature is written next to the content, which is read again.
  BioPtr content(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  BioPtr out(BIO_new(BIO_s_mem()));
  Require(out && SMIME_write_PKCS7(out.get(), p7.get(), content.get(), kFlags) == 1, "SMIME_write_PKCS7");
  char* data = nullptr;
  const long size = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<size_t>(size));
}

}  // namespace tcap::security
