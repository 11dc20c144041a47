#pragma once
/// @file The public-key material of a secured rig, made in process with libcrypto: one
/// certificate authority (it issues every node's identity and signs the governance and
/// permissions documents, which DDS Security allows to be the same CA), node identities,
/// and S/MIME signing as the DDS Security specification requires (PKCS#7, text/plain).
/// Keys are EC P-256, which Cyclone's PKI-DH plugin accepts (as it does RSA-2048).

#include <openssl/evp.h>
#include <openssl/x509.h>

#include <string>

#include "common/dds/openssl_util.h"

namespace tcap::security {

/// A key pair and the certificate for its public key.
struct KeyAndCertificate {
  dds::OpenSslPtr<EVP_PKEY, EVP_PKEY_free> key;
  dds::OpenSslPtr<X509, X509_free> certificate;
};

/// How long certificates (and the permissions grants) are valid.
struct PkiOptions {
  int valid_days = 3650;  ///< from one hour before now; must be >= 1
  /// The O= attribute of every subject (the CA's and the nodes').
  std::string organisation = "tcap";
  /// @throws std::invalid_argument naming the field.
  void Validate() const;
};

/// The subject of node `node` as DDS Security permissions name it (RFC 4514 form, no
/// spaces: Cyclone compares attribute by attribute), e.g. "CN=edge-0,O=tcap".
std::string SubjectName(const std::string& node, const PkiOptions& options);

/// A self-signed CA (CN=`common_name`): basic constraints CA:TRUE, key usage for signing
/// certificates and documents.
/// @throws std::runtime_error with OpenSSL's reason when a step fails.
KeyAndCertificate MakeAuthority(const std::string& common_name, const PkiOptions& options);

/// A node identity (CN=`node`) issued by `ca`: an end-entity certificate for signatures
/// and key agreement.
/// @throws std::runtime_error with OpenSSL's reason when a step fails.
KeyAndCertificate MakeIdentity(const KeyAndCertificate& ca, const std::string& node, const PkiOptions& options);

/// The PEM text of a certificate.
std::string CertificatePem(const X509& certificate);
/// The PEM text (PKCS#8, unencrypted: the node reads it unattended) of a private key.
std::string PrivateKeyPem(const EVP_PKEY& key);

/// `text` signed by `signer` as S/MIME: multipart/signed with a text/plain part and a
/// detached PKCS#7 signature, the form Cyclone's access control plugin verifies.
/// @throws std::runtime_error with OpenSSL's reason when signing fails.
std::string SignSmime(const std::string& text, const KeyAndCertificate& signer);

}  // namespace tcap::security
