/* Tables and manifests on disk (see output.h).  SHA-256 comes from nettle, a
   small, well-kept library (Debian's nettle-dev, GnuTLS's crypto core). */

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#include <nettle/sha2.h>
#include "io/alloc.h"
#include "io/output.h"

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
    char tmp[1100];
    int fd;
    size_t done = 0;
    snprintf(tmp, sizeof(tmp), "%s.tmp", path);
    fd = open(tmp, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0)
        return snprintf(msg, msglen, "%s: %s", tmp, strerror(errno)), -1;
    while (done < len)
    {
        ssize_t w = write(fd, (const char *) data + done, len - done);
        if (w < 0)
        {
            snprintf(msg, msglen, "%s: %s", tmp, strerror(errno));
            close(fd);
            unlink(tmp);
            return -1;
        }
        done += w;
    }
    if (fsync(fd) != 0 || close(fd) != 0 || rename(tmp, path) != 0)
    {
        snprintf(msg, msglen, "%s: %s", path, strerror(errno));
        unlink(tmp);
        return -1;
    }
    return 0;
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
    char p[1024];
    size_t i;
    snprintf(p, sizeof(p), "%s", dir);
    for (i = 1; i <= strlen(p); i++)
        if (p[i] == '/' || p[i] == '\0')
        {
            char c = p[i];
            p[i] = '\0';
            if (mkdir(p, 0755) != 0 && errno != EEXIST)
                return snprintf(msg, msglen, "%s: %s", p, strerror(errno)), -1;
            p[i] = c;
        }
    return 0;
}

FILE *
out_gnuplot_open(void)
{
    FILE *g;
    if (system("command -v gnuplot >/dev/null 2>&1") != 0)
    {
        fprintf(stderr, "capmob: gnuplot is not installed: no PNG written (the table is complete)\n");
        return NULL;
    }
    g = popen("gnuplot", "w");
    if (g == NULL)
        fprintf(stderr, "capmob: cannot start gnuplot: no PNG written (the table is complete)\n");
    return g;
}

void
out_gnuplot_close(FILE *g, const char *png)
{
    if (pclose(g) != 0)
        fprintf(stderr, "capmob: gnuplot failed: %s may be incomplete\n", png);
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
