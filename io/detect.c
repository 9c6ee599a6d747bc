/* detect.c — see detect.h. */
#include "detect.h"

#include "bytes.h"

#include <ctype.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "csv.h"
#include "h5msc.h"
#include "op2.h"
#include "op4.h"
#include "punch.h"

#define SNIFF_BYTES 4096

/* CSV: printable text whose first non-comment line has a comma. */
static int csv_sniff(const unsigned char *p, ssize_t n)
{
    ssize_t i = 0;
    while (i < n) {
        if (p[i] == '#') { /* comment line */
            while (i < n && p[i] != '\n')
                i++;
            i++;
            continue;
        }
        int comma = 0;
        for (; i < n && p[i] != '\n'; i++) {
            if (p[i] == ',')
                comma = 1;
            else if (!isprint(p[i]) && p[i] != '\r' && p[i] != '\t')
                return 0;
        }
        return comma;
    }
    return 0;
}

int gm_detect_format(const char *path, const char **fmt, gm_err *e)
{
    struct stat st;
    int fd = gm_open_regular(path, &st, e);
    if (fd < 0)
        return GMSS_E_IO;
    unsigned char buf[SNIFF_BYTES];
    ssize_t n = read(fd, buf, sizeof buf);
    int err = errno;
    close(fd);
    if (n < 0)
        return gm_err_set(e, GMSS_E_IO, "%s: cannot read: %s", path,
                          strerror(err));
    if (n == 0)
        return gm_err_set(e, GMSS_E_FORMAT, "%s: empty file (0 bytes)", path);

    /* Files gmss recognises but does not read, named by how they start:
     * OUTPUT2 written with FORM=FORMATTED starts with its character set;
     * HDF5's signature 89 'HDF' 0d 0a 1a 0a without its 0d is a file that
     * went through a CRLF -> LF conversion, which also shifted every offset
     * in it */
    static const struct {
        const char *start;
        const char *why;
    } refused[] = {
        { "X 0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ",
          "a formatted OUTPUT2 file (ASSIGN OUTPUT2 ... FORM=FORMATTED), "
          "which gmss does not read; write the OP2 unformatted (the default "
          "form)" },
        { "\x89HDF\n\x1a\n",
          "an HDF5 signature with its carriage return (byte 0x0d) missing: "
          "the file went through a text-mode line-ending conversion (git "
          "autocrlf or text attributes, FTP ASCII mode) and is damaged; copy "
          "it again in binary mode" },
    };
    for (size_t i = 0; i < sizeof refused / sizeof refused[0]; i++) {
        size_t k = strlen(refused[i].start);
        if ((size_t)n >= k && memcmp(buf, refused[i].start, k) == 0)
            return gm_err_set(e, GMSS_E_FORMAT, "%s: byte 0: %s", path,
                              refused[i].why);
    }
    if (gm_h5msc_sniff(buf, n))
        *fmt = GM_FMT_HDF5;
    else if (gm_op2_sniff(buf, n))
        *fmt = GM_FMT_OP2;
    else if (gm_op4_sniff(buf, n))
        *fmt = GM_FMT_OP4;
    else if (gm_punch_sniff(buf, n))
        *fmt = GM_FMT_PUNCH;
    else if (csv_sniff(buf, n))
        *fmt = GM_FMT_CSV;
    else {
        char shown[49];
        int k = 0;
        for (ssize_t i = 0; i < n && k < 48; i++)
            shown[k++] = isprint(buf[i]) ? (char)buf[i] : '.';
        shown[k] = '\0';
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: not a format gmss reads (OP2, punch, HDF5, "
                          "OP4, CSV); first bytes: \"%s\"",
                          path, shown);
    }
    return GMSS_OK;
}

int gm_read_any(const char *path, const gm_read_opts *o, gm_file *out,
                gm_err *e)
{
    gm_file_init(out);
    const char *fmt = NULL;
    int st = gm_detect_format(path, &fmt, e);
    if (st)
        return st;
    if (strcmp(fmt, GM_FMT_OP2) == 0)
        st = gm_op2_read(path, o, out, e);
    else if (strcmp(fmt, GM_FMT_HDF5) == 0)
        st = gm_h5msc_read(path, o, out, e);
    else if (strcmp(fmt, GM_FMT_OP4) == 0)
        st = gm_op4_read(path, o, out, e);
    else if (strcmp(fmt, GM_FMT_PUNCH) == 0)
        st = gm_punch_read(path, o, out, e);
    else
        st = gm_csv_read(path, o, out, e);
    if (st) {
        gm_file_free(out);
        return st;
    }
    snprintf(out->path, sizeof out->path, "%s", path);
    return GMSS_OK;
}
