/*
 * A data-transfer property list sized to the transfer (HDF5 1.10).
 *
 * HDF5 converts a compound read or write through a type-conversion buffer
 * (and a background buffer) of the transfer list's size, 1 MiB by default,
 * allocated zeroed for every H5Dread / H5Dwrite whatever the number of
 * rows: for the small tables of a NASTRAN HDF5 file that was most of a
 * read's time (test_h5msc's 180 edited files: 0.3-0.9 s a read, spent in
 * memset and page faults).  gm_h5_xfer() gives a list whose buffers hold
 * the whole transfer, between one element and that default.
 */
#ifndef GMSS_IO_H5XFER_H
#define GMSS_IO_H5XFER_H

#include <hdf5.h>
#include <stddef.h>

#define GM_H5_XFER_MAX ((size_t)1 << 20) /* HDF5's default buffer size */

/* A transfer list for nelem elements of at most elsize bytes (the larger
 * of the file and memory types); H5P_DEFAULT when one cannot be made.
 * Close it with gm_h5_xfer_close(). */
static inline hid_t gm_h5_xfer(size_t nelem, size_t elsize)
{
    if (elsize == 0)
        return H5P_DEFAULT;
    size_t want = nelem > GM_H5_XFER_MAX / elsize ? GM_H5_XFER_MAX
                                                  : nelem * elsize;
    if (want < elsize)
        want = elsize;
    if (want >= GM_H5_XFER_MAX)
        return H5P_DEFAULT;
    hid_t x = H5Pcreate(H5P_DATASET_XFER);
    if (x < 0)
        return H5P_DEFAULT;
    if (H5Pset_buffer(x, want, NULL, NULL) < 0) {
        H5Pclose(x);
        return H5P_DEFAULT;
    }
    return x;
}

static inline void gm_h5_xfer_close(hid_t x)
{
    if (x != H5P_DEFAULT)
        H5Pclose(x);
}

/* H5Dwrite of nrow rows of the compound types mt (memory) and ft (file)
 * through a transfer list sized to them. */
static inline herr_t gm_h5_write_rows(hid_t d, hid_t mt, hid_t ft,
                                      size_t nrow, const void *buf)
{
    size_t ms = H5Tget_size(mt), fs = H5Tget_size(ft);
    hid_t xf = gm_h5_xfer(nrow ? nrow : 1, ms > fs ? ms : fs);
    herr_t rc = H5Dwrite(d, mt, H5S_ALL, H5S_ALL, xf, buf);
    gm_h5_xfer_close(xf);
    return rc;
}

#endif
