#include "common/cli.h"

#include <omp.h>
#include <openssl/evp.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <new>
#include <stdexcept>

#include "common/errors.h"

namespace hv {

namespace {
// One line, at most about 1,000 characters: a message that echoes a huge value (a 10 MB
// structure name, a path built from it) keeps its start (file, line, key) and its end.
std::string one_line(std::string m) {
  for (char& c : m)
    if (c == '\n' || c == '\r') c = ' ';
  if (m.size() > 1000) m = m.substr(0, 700) + " ... " + m.substr(m.size() - 250);
  return m;
}
}  // namespace

int run_guarded(const std::string& program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << program << ": error: " << one_line(e.what()) << std::endl;
    return kExitBadInput;
  } catch (const ConvergenceError& e) {
    std::cerr << program << ": not converged: " << one_line(e.what()) << std::endl;
    return kExitNoConvergence;
  } catch (const GuardError& e) {
    std::cerr << program << ": run stopped: " << one_line(e.what()) << std::endl;
    return kExitGuard;
  } catch (const OutputError& e) {
    std::cerr << program << ": cannot write: " << one_line(e.what()) << std::endl;
    return kExitOutput;
  } catch (const std::bad_alloc&) {
    std::cerr << program << ": out of memory: the input asks for more memory than this machine has"
              << std::endl;
    return kExitOutOfMemory;
  } catch (const std::exception& e) {
    std::cerr << program << ": internal error: " << one_line(e.what()) << std::endl;
    return 1;
  }
}

int threads_for(const std::string& program, int n) {
  const int procs = omp_get_num_procs();
  if (n <= procs) return n;
  std::cerr << program << ": warning: --threads " << n << " is more than the " << procs
            << " processors available: using " << procs << std::endl;
  return procs;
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
