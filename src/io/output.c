/* Tables and manifests on disk (see output.h).  SHA-256 comes from nettle, a
   small, well-kept library (Debian's nettle-dev, GnuTLS's crypto core). */

#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <linux/fs.h>
#include <sys/syscall.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#include <nettle/sha2.h>
#include "io/alloc.h"
#include "io/output.h"
#include "style.h"            /* tools/figure-style.gp, made by CMake */

void
out_sha256_hex(char hex[65], const void *data, size_t len)
{
    struct sha256_ctx ctx;
    unsigned char d[SHA256_DIGEST_SIZE];
    int i;
    sha256_init(&ctx);
    sha256_update(&ctx, len, data);
    sha256_digest(&ctx, SHA256_DIGEST_SIZE, d);
    for (i = 0; i < SHA256_DIGEST_SIZE; i++)
        snprintf(hex + 2 * i, 3, "%02x", d[i]);
}

int
out_write_atomic(const char *path, const void *data, size_t len, char *msg, size_t msglen)
{
    size_t l = strlen(path) + 16, done = 0;
    char *tmp = io_malloc(l);
    int fd, r = -1;
    /* a fresh name, O_EXCL | O_NOFOLLOW: a planted link is neither followed
       nor truncated */
    snprintf(tmp, l, "%s.XXXXXX", path);
    fd = mkostemp(tmp, O_CLOEXEC);
    if (fd < 0)
    {
        snprintf(msg, msglen, "%s: %s", path, strerror(errno));
        free(tmp);
        return -1;
    }
    fchmod(fd, 0644);
    while (done < len)
    {
        ssize_t w = write(fd, (const char *) data + done, len - done);
        if (w < 0 && errno == EINTR)
            continue;
        if (w < 0)
            break;
        done += (size_t) w;
    }
    if (done == len && fsync(fd) == 0 && close(fd) == 0 && rename(tmp, path) == 0)
        r = 0;
    else
    {
        snprintf(msg, msglen, "%s: %s", path, strerror(errno));
        if (done != len)
            close(fd);
        unlink(tmp);
    }
    free(tmp);
    return r;
}

char *
out_read_file(const char *path, size_t *len, char *msg, size_t msglen)
{
    FILE *fp = fopen(path, "rb");
    char *buf;
    long size;
    if (fp == NULL)
    {
        snprintf(msg, msglen, "%s: %s", path, strerror(errno));
        return NULL;
    }
    fseek(fp, 0, SEEK_END);
    size = ftell(fp);
    fseek(fp, 0, SEEK_SET);
    buf = io_malloc(size + 1);
    if ((long) fread(buf, 1, size, fp) != size)
    {
        snprintf(msg, msglen, "%s: read error", path);
        fclose(fp);
        free(buf);
        return NULL;
    }
    fclose(fp);
    buf[size] = '\0';
    *len = size;
    return buf;
}

void
out_date(char buf[32])
{
    const char *sde = getenv("SOURCE_DATE_EPOCH");
    time_t t = sde != NULL ? (time_t) strtoll(sde, NULL, 10) : time(NULL);
    struct tm tm;
    gmtime_r(&t, &tm);
    strftime(buf, 32, "%Y-%m-%dT%H:%M:%SZ", &tm);
}

int
out_mkdir(const char *dir, char *msg, size_t msglen)
{
    char *p = io_strdup(dir);                 /* any length: no fixed buffer */
    size_t i, n = strlen(p);
    for (i = 1; i <= n; i++)
        if (p[i] == '/' || p[i] == '\0')
        {
            char c = p[i];
            p[i] = '\0';
            if (mkdir(p, 0755) != 0 && errno != EEXIST)
                return snprintf(msg, msglen, "%s: %s", p, strerror(errno)), free(p), -1;
            p[i] = c;
        }
    free(p);
    return 0;
}

const char *
out_plot_terminal(const char *path)
{
    const char *dot = strrchr(path, '.');
    if (dot == NULL)
        return NULL;
    if (!strcasecmp(dot, ".png"))
        return "pngcairo";
    if (!strcasecmp(dot, ".svg"))
        return "svg dynamic";
    if (!strcasecmp(dot, ".pdf"))
        return "pdfcairo";
    return NULL;
}

int
out_plot_check(const char *path, char *msg, size_t msglen)
{
    int fd;
    struct stat st;
    if (out_plot_terminal(path) == NULL)
        return snprintf(msg, msglen, "%s: the plot's format comes from its extension: .png, .svg or .pdf", path), -1;
    if (strpbrk(path, "'\n\\") != NULL)   /* gnuplot reads the name between single quotes */
        return snprintf(msg, msglen, "%s: a plot's file name may not hold a quote, a backslash or a newline", path), -1;
    if (system("command -v gnuplot >/dev/null 2>&1") != 0)
        return snprintf(msg, msglen, "%s: gnuplot is not installed (apt-get install gnuplot-nox): no plot", path), -1;
    /* create it (and remove it again) or open the one there, without truncating */
    if ((fd = open(path, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW, 0644)) >= 0)
        return close(fd), unlink(path), 0;
    if (errno == EEXIST && (fd = open(path, O_WRONLY | O_NOFOLLOW)) >= 0)
    {
        int reg = fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
        close(fd);
        if (reg)
            return 0;
        errno = EINVAL;
    }
    return snprintf(msg, msglen, "%s: cannot write the plot here (%s)", path,
                    errno == EINVAL ? "not a regular file" : strerror(errno)), -1;
}

FILE *
out_plot_open(const char *path, const char *size, char *msg, size_t msglen)
{
    const char *term = out_plot_terminal(path);
    FILE *g;
    if (out_plot_check(path, msg, msglen) != 0)
        return NULL;
    if ((g = popen("gnuplot", "w")) == NULL)
        return snprintf(msg, msglen, "%s: cannot start gnuplot", path), NULL;
    /* the fonts of the cairo terminals; svg takes its size in pixels too */
    fprintf(g, "set terminal %s size %s font 'sans,10'\nset output '%s'\n%s", term, size, path, capmob_figure_style);
    return g;
}

int
out_plot_close(FILE *g, const char *path, char *msg, size_t msglen)
{
    struct stat st;
    fprintf(g, "set output\n");
    if (pclose(g) != 0 || stat(path, &st) != 0 || st.st_size == 0)
        return snprintf(msg, msglen, "%s: gnuplot could not write the plot", path), -1;
    return 0;
}

FILE *
out_temp_file(char *name_template)
{
    int fd = mkstemp(name_template);
    FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (f == NULL)
        fprintf(stderr, "capmob: error: cannot create a temporary file (%s)\n", name_template);
    return f;
}

/* ---- an output directory written all at once (docs/security.md) */

char *
out_join(const char *a, const char *b)
{
    size_t l = strlen(a) + strlen(b) + 2;
    char *s = io_malloc(l);
    snprintf(s, l, "%s/%s", a, b);
    return s;
}

/* is dir an existing directory with entries (1), an empty one (0), absent
   (-1), or something else (-2, with errno) */
static int
_dir_state(const char *dir)
{
    struct stat st;
    DIR *d;
    struct dirent *e;
    int full = 0;
    if (lstat(dir, &st) != 0)
        return errno == ENOENT ? -1 : -2;
    if (!S_ISDIR(st.st_mode))
        return errno = ENOTDIR, -2;
    if ((d = opendir(dir)) == NULL)
        return -2;
    while (!full && (e = readdir(d)) != NULL)
        full = strcmp(e->d_name, ".") && strcmp(e->d_name, "..");
    closedir(d);
    return full;
}

int
out_dir_begin(out_dir_t *d, const char *target, int force, char *msg, size_t msglen)
{
    const char *slash;
    char *base, *parent, *tmpl;
    size_t l = strlen(target);
    int state;
    memset(d, 0, sizeof(*d));
    while (l > 1 && target[l - 1] == '/')
        l--;                                  /* "out/" is "out" */
    d->target = io_malloc(l + 1);
    memcpy(d->target, target, l);
    d->target[l] = '\0';
    d->force = force;
    state = _dir_state(d->target);
    if (state == -2)
        return snprintf(msg, msglen, "%s: %s", d->target, strerror(errno)), out_dir_abort(d), -1;
    if (state == 1 && !force)
        return snprintf(msg, msglen, "%s: the directory exists and is not empty (an earlier run?): give "
                        "another directory, or --force to replace it as a whole", d->target), out_dir_abort(d), -1;
    slash = strrchr(d->target, '/');
    parent = slash == NULL ? io_strdup(".") : slash == d->target ? io_strdup("/")
        : strndup(d->target, slash - d->target);
    base = io_strdup(slash ? slash + 1 : d->target);
    if (parent == NULL || out_mkdir(parent, msg, msglen) != 0)
        return free(parent), free(base), out_dir_abort(d), -1;
    /* the staging directory beside the target (one file system: one rename),
       mode 0700, its name unpredictable */
    l = strlen(parent) + strlen(base) + 32;
    tmpl = io_malloc(l);
    snprintf(tmpl, l, "%s/.%s.capmob-XXXXXX", parent, base);
    d->parent = parent;
    free(base);
    if (mkdtemp(tmpl) == NULL)
    {
        snprintf(msg, msglen, "%s: cannot create a directory beside it: %s", d->target, strerror(errno));
        free(tmpl);
        return out_dir_abort(d), -1;
    }
    d->stage = tmpl;
    return 0;
}

int
out_dir_write(out_dir_t *d, const char *name, const void *data, size_t len, char *msg, size_t msglen)
{
    char *path;
    int fd;
    size_t done = 0;
    if (d->nfiles == OUT_DIR_MAX_FILES || strchr(name, '/') != NULL)
        return snprintf(msg, msglen, "%s: not a file name for the output", name), -1;
    path = out_join(d->stage, name);
    /* O_EXCL | O_NOFOLLOW: nothing planted in its place is followed or reused */
    fd = open(path, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0)
        return snprintf(msg, msglen, "%s/%s: %s", d->target, name, strerror(errno)), free(path), -1;
    d->files[d->nfiles++] = io_strdup(name);
    while (done < len)
    {
        ssize_t w = write(fd, (const char *) data + done, len - done);
        if (w < 0 && errno == EINTR)
            continue;
        if (w < 0)
        {
            snprintf(msg, msglen, "%s/%s: %s", d->target, name, strerror(errno));
            close(fd);
            free(path);
            return -1;
        }
        done += (size_t) w;
    }
    if (fsync(fd) != 0 || close(fd) != 0)
    {
        snprintf(msg, msglen, "%s/%s: %s", d->target, name, strerror(errno));
        free(path);
        return -1;
    }
    free(path);
    return 0;
}

/* fsync a directory (its entries made durable) */
static int
_sync_dir(const char *dir)
{
    int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC), r;
    if (fd < 0)
        return -1;
    r = fsync(fd);
    close(fd);
    return r;
}

/* removes the staging directory and the files written in it */
static void
_remove_stage(out_dir_t *d, const char *dir)
{
    int k;
    for (k = 0; k < d->nfiles; k++)
    {
        char *p = out_join(dir, d->files[k]);
        unlink(p);
        free(p);
    }
    rmdir(dir);
}

int
out_dir_commit(out_dir_t *d, char *msg, size_t msglen)
{
    int state = _dir_state(d->target), r;
    mode_t mask = umask(0);
    umask(mask);
    /* mkdtemp made it 0700: the run's directory gets the usual mode */
    if (chmod(d->stage, 0777 & ~mask) != 0 || _sync_dir(d->stage) != 0)
        return snprintf(msg, msglen, "%s: %s", d->target, strerror(errno)), -1;
    if (state == 0)
        rmdir(d->target);                     /* an empty directory: taken over */
    if (state == 1 && d->force)
        /* the old run and the new swap places in one step; the old is then removed */
        r = (int) syscall(SYS_renameat2, AT_FDCWD, d->stage, AT_FDCWD, d->target, RENAME_EXCHANGE);
    else if (state == 1)
        return snprintf(msg, msglen, "%s: another run wrote the directory meanwhile: nothing written "
                        "(--force replaces it)", d->target), -1;
    else
        /* the target must still be absent: a directory made meanwhile is not replaced */
        r = (int) syscall(SYS_renameat2, AT_FDCWD, d->stage, AT_FDCWD, d->target, RENAME_NOREPLACE);
    if (r != 0)
        return snprintf(msg, msglen, "%s: %s%s", d->target, strerror(errno),
                        errno == EEXIST || errno == ENOTEMPTY ? " (another run wrote it meanwhile: nothing written)" : ""), -1;
    if (state == 1)
    {
        /* the old directory now sits at the staging name: remove what a run
           writes there, and the directory if that empties it */
        DIR *od = opendir(d->stage);
        struct dirent *e;
        if (od != NULL)
        {
            while ((e = readdir(od)) != NULL)
                if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
                {
                    char *p = out_join(d->stage, e->d_name);
                    struct stat st;
                    if (lstat(p, &st) == 0 && S_ISREG(st.st_mode))
                        unlink(p);
                    free(p);
                }
            closedir(od);
        }
        if (rmdir(d->stage) != 0)
            fprintf(stderr, "capmob: the replaced directory is kept at %s (it held more than a run's files)\n",
                    d->stage);
    }
    _sync_dir(d->parent);
    d->committed = 1;
    return 0;
}

void
out_dir_abort(out_dir_t *d)
{
    int k;
    if (d->stage != NULL && !d->committed)
        _remove_stage(d, d->stage);
    for (k = 0; k < d->nfiles; k++)
        free(d->files[k]);
    free(d->stage);
    free(d->parent);
    free(d->target);
    memset(d, 0, sizeof(*d));
}
