/* A full disk on demand, for tests (LD_PRELOAD). Counts the write calls the program makes to regular
 * files; from the one numbered PFSPH_FAIL_WRITE (1-based) on, the disk is full: that call writes
 * half its bytes (as Linux does when space runs out mid-call) and every later one fails with
 * ENOSPC. PFSPH_WRITE_COUNT_FILE names a file that receives the number of counted calls at exit,
 * so a test can first count a run's writes and then fail each in turn. Pipes, terminals and
 * devices are not counted: the program's messages go on. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <unistd.h>

typedef ssize_t (*write_fn)(int, const void*, size_t);
typedef ssize_t (*pwrite_fn)(int, const void*, size_t, off_t);
typedef ssize_t (*writev_fn)(int, const struct iovec*, int);

static long counted = 0;

static int is_regular(int fd) {
  struct stat s;
  return fstat(fd, &s) == 0 && S_ISREG(s.st_mode);
}

/* How much of `size` bytes the next counted call may write: all, half (the call that fills the
 * disk) or none (-1: fail). */
static long long allowance(int fd, size_t size) {
  if (!is_regular(fd)) return (long long)size;
  const char* at = getenv("PFSPH_FAIL_WRITE");
  const long n = ++counted;
  if (!at) return (long long)size;
  const long fail = atol(at);
  if (fail <= 0 || n < fail) return (long long)size;
  if (n == fail && size > 1) return (long long)(size / 2);
  return -1;
}

/* allowance(), with errno set to ENOSPC where the call is to fail. */
static long long allowed_bytes(int fd, size_t size) {
  const long long allowed = allowance(fd, size);
  if (allowed < 0) errno = ENOSPC;
  return allowed;
}

ssize_t write(int fd, const void* data, size_t size) {
  static write_fn real = 0;
  if (!real) real = (write_fn)dlsym(RTLD_NEXT, "write");
  const long long allowed = allowed_bytes(fd, size);
  if (allowed < 0) return -1;
  return real(fd, data, (size_t)allowed);
}

ssize_t pwrite(int fd, const void* data, size_t size, off_t offset) {
  static pwrite_fn real = 0;
  if (!real) real = (pwrite_fn)dlsym(RTLD_NEXT, "pwrite");
  const long long allowed = allowed_bytes(fd, size);
  if (allowed < 0) return -1;
  return real(fd, data, (size_t)allowed, offset);
}

ssize_t pwrite64(int fd, const void* data, size_t size, off_t offset) { return pwrite(fd, data, size, offset); }

ssize_t writev(int fd, const struct iovec* parts, int count) {
  static writev_fn real = 0;
  if (!real) real = (writev_fn)dlsym(RTLD_NEXT, "writev");
  size_t size = 0;
  for (int i = 0; i < count; ++i) size += parts[i].iov_len;
  const long long allowed = allowed_bytes(fd, size);
  if (allowed < 0) return -1;
  if ((size_t)allowed == size) return real(fd, parts, count);
  /* The short call: the first `allowed` bytes only. */
  size_t left = (size_t)allowed;
  ssize_t total = 0;
  for (int i = 0; i < count && left > 0; ++i) {
    const size_t part = parts[i].iov_len < left ? parts[i].iov_len : left;
    static write_fn plain = 0;
    if (!plain) plain = (write_fn)dlsym(RTLD_NEXT, "write");
    const ssize_t put = plain(fd, parts[i].iov_base, part);
    if (put < 0) return total > 0 ? total : put;
    total += put;
    left -= (size_t)put;
  }
  return total;
}

__attribute__((destructor)) static void report_count(void) {
  const char* file = getenv("PFSPH_WRITE_COUNT_FILE");
  if (!file) return;
  FILE* out = fopen(file, "w");
  if (!out) return;
  const long n = counted;
  unsetenv("PFSPH_FAIL_WRITE");  /* the report itself must get through */
  fprintf(out, "%ld\n", n);
  fclose(out);
}
