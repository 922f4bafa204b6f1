#include "common/cli.h"

#include <openssl/evp.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "common/errors.h"

namespace hv {

int run_guarded(const std::string& program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << program << ": error: " << e.what() << std::endl;
    return kExitBadInput;
  } catch (const ConvergenceError& e) {
    std::cerr << program << ": not converged: " << e.what() << std::endl;
    return kExitNoConvergence;
  } catch (const GuardError& e) {
    std::cerr << program << ": run stopped: " << e.what() << std::endl;
    return kExitGuard;
  } catch (const std::exception& e) {
    std::cerr << program << ": failure: " << e.what() << std::endl;
    return 1;
  }
}

std::string sha256_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  EVP_MD_CTX* ctx = EVP_MD_CTX_new();
  EVP_DigestInit_ex(ctx, EVP_sha256(), nullptr);
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    if (in.gcount() > 0) EVP_DigestUpdate(ctx, buf, size_t(in.gcount()));
  }
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_DigestFinal_ex(ctx, md, &len);
  EVP_MD_CTX_free(ctx);
  std::string hex;
  char b[3];
  for (unsigned i = 0; i < len; ++i) {
    std::snprintf(b, sizeof b, "%02x", md[i]);
    hex += b;
  }
  return hex;
}

}  // namespace hv
