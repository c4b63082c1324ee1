/*
 * tmpfiles.c - the temporary files and folders of this process, so that an
 * interrupt (SIGINT, SIGTERM) can remove them (base.h). Registering and
 * releasing take a mutex; removing all of them only reads the table and
 * makes system calls that are async-signal-safe (unlink, openat,
 * getdents64, unlinkat, close), so a signal handler may do it.
 */
#define _GNU_SOURCE
#include "base/base.h"

#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/syscall.h>
#include <unistd.h>

_Static_assert(sizeof(sigset_t) <= sizeof(hn_tmp_sigmask), "a sigset_t fits");

#define MAX_TMP 512 /* a report stages one PNG per page (at most 256) and its PDF */
#define MAX_DEPTH 8 /* folders inside a staged folder: DIR/.staging/case3_mme/Channel */

static struct {
    volatile sig_atomic_t used; /* 0 free, 1 a file, 2 a folder and all it holds */
    char path[PATH_MAX];
} table[MAX_TMP];
static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;

static int enter(const char *path, int kind)
{
    int slot = -1;
    pthread_mutex_lock(&lock);
    for (int i = 0; i < MAX_TMP && slot < 0; i++)
        if (!table[i].used) {
            snprintf(table[i].path, sizeof table[i].path, "%s", path);
            table[i].used = kind; /* only once the path is whole */
            slot = i;
        }
    pthread_mutex_unlock(&lock);
    return slot;
}

int hn_tmp_register(const char *path) { return enter(path, 1); }

int hn_tmp_register_tree(const char *path) { return enter(path, 2); }

void hn_tmp_signals_hold(hn_tmp_sigmask *old)
{
    sigset_t block;
    sigemptyset(&block);
    sigaddset(&block, SIGINT);
    sigaddset(&block, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &block, (sigset_t *)old->bytes);
}

void hn_tmp_signals_release(const hn_tmp_sigmask *old)
{
    pthread_sigmask(SIG_SETMASK, (const sigset_t *)old->bytes, NULL);
}

void hn_tmp_release(int slot)
{
    if (slot < 0 || slot >= MAX_TMP)
        return;
    pthread_mutex_lock(&lock);
    table[slot].used = 0;
    pthread_mutex_unlock(&lock);
}

/* The entries of getdents64(2): the kernel's layout. */
struct dirent64_raw {
    unsigned long long ino;
    long long off;
    unsigned short reclen;
    unsigned char type;
    char name[];
};

/* Remove folder `name` in folder fd `at` and everything in it, with system
 * calls only (no allocation: a signal handler calls this). Entries are
 * read again until a pass removes nothing, since removing while reading
 * may skip some. */
static void remove_tree_at(int at, const char *name, int depth)
{
    int fd = openat(at, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) {
        unlinkat(at, name, 0);
        return;
    }
    char buf[1024] __attribute__((aligned(8)));
    for (int removed = 1, pass = 0; removed && pass < 64; pass++) {
        removed = 0;
        lseek(fd, 0, SEEK_SET);
        long n;
        while ((n = syscall(SYS_getdents64, fd, buf, sizeof buf)) > 0)
            for (long off = 0; off < n;) {
                struct dirent64_raw *e = (struct dirent64_raw *)(buf + off);
                off += e->reclen;
                if (!strcmp(e->name, ".") || !strcmp(e->name, ".."))
                    continue;
                if (unlinkat(fd, e->name, 0) == 0)
                    removed = 1;
                else if ((errno == EISDIR || errno == EPERM) && depth < MAX_DEPTH) {
                    remove_tree_at(fd, e->name, depth + 1);
                    removed = 1;
                }
            }
    }
    close(fd);
    unlinkat(at, name, AT_REMOVEDIR);
}

void hn_tmp_remove_tree(const char *path) { remove_tree_at(AT_FDCWD, path, 0); }

void hn_tmp_remove_all(void)
{
    for (int i = 0; i < MAX_TMP; i++)
        if (table[i].used == 1)
            unlink(table[i].path);
        else if (table[i].used == 2)
            remove_tree_at(AT_FDCWD, table[i].path, 0);
}

/* ---- interrupts held off while an output set moves into place ---------------- */
static volatile sig_atomic_t held;    /* hn_tmp_hold depth */
static volatile sig_atomic_t pending; /* a signal that came while held, or 0 */

static void (*also)(void);

void hn_tmp_on_signal_also(void (*fn)(void)) { also = fn; }

static void remove_and_exit(int sig)
{
    hn_tmp_remove_all();
    if (also)
        also();
    _exit(128 + sig);
}

void hn_tmp_on_signal(int sig)
{
    if (__atomic_load_n(&held, __ATOMIC_SEQ_CST) > 0) {
        pending = sig;
        return;
    }
    remove_and_exit(sig);
}

void hn_tmp_hold(void) { __atomic_add_fetch(&held, 1, __ATOMIC_SEQ_CST); }

void hn_tmp_unhold(void)
{
    if (__atomic_sub_fetch(&held, 1, __ATOMIC_SEQ_CST) == 0 && pending)
        remove_and_exit(pending);
}
