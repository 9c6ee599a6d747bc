/* h5msc.h — reader for MSC Nastran's HDF5 result files (MDLPRM,HDF5).
 *
 * The module is named h5msc, not hdf5, so that its header never shadows the
 * HDF5 library's own <hdf5.h>.
 *
 * What is read (dataset paths as MSC writes them; doc/formats-hdf5.md):
 *   /NASTRAN/RESULT/DOMAINS              domain id -> SUBCASE, MODE, ...
 *   /NASTRAN/RESULT/SUMMARY/EIGENVALUE   MODE ORDER EIGEN OMEGA FREQ MASS STIFF
 *   /NASTRAN/RESULT/NODAL/EIGENVECTOR    ID X Y Z RX RY RZ DOMAIN_ID
 *   /NASTRAN/INPUT/NODE/GRID             ID CP X[3] CD PS SEID
 *   /NASTRAN/INPUT/NODE/SPOINT, EPOINT   ID (point kinds)
 *   /NASTRAN/RESULT/ELEMENTAL/ELEMENT_FORCE/<TYPE>, .../STRESS/<TYPE>
 * Compound types are read field by field by NAME into a memory type this
 * module builds (H5Tget_member_index), so member order and the precision of
 * the file's fields (int32/int64, float/double) do not matter.
 *
 * Crash containment: HDF5 itself can crash on a damaged file (Debian's
 * 1.10.8 dereferences NULL in H5Gget_info on a broken symbol-table B-tree,
 * doc/bad-inputs.md finding 7).  So gm_h5msc_read first runs the same read
 * in a fork()ed child (io/isolate.h) and reads in the calling process only
 * when the child ended normally; a crash inside libhdf5 becomes
 * GMSS_E_FORMAT naming the file.  This costs one extra read of the file.
 * GMSS_HDF5_ISOLATE=0 in the environment turns the check off.
 *
 * Threading: gmss's own HDF5 use (this reader and io/h5msc_write.c) holds
 * one process-wide mutex, gm_h5_lock(), for a whole read or write, so no
 * gmss thread is inside HDF5 when the checking child is forked.  The reader switches HDF5's automatic error
 * printing off for the calling thread for the duration of one call and
 * restores the previous handler before returning (HDF5 keeps that handler
 * per thread in thread-safe builds; a build without thread safety must not
 * be called from two threads at once anyway).
 */
#ifndef GM_H5MSC_H
#define GM_H5MSC_H

#include <stdint.h>

#include "modeset.h"

/* Read the MSC-layout HDF5 file at path into out.
 *
 *   path  file to read (never modified).
 *   o     what to load (NULL: gm_read_opts_default): o->subcase selects one
 *         subcase (0 all), o->want_shapes loads eigenvectors (when 0 the
 *         points are still listed, shape stays NULL), o->want_elements loads
 *         element forces and stresses; notices go to o->log as well.
 *   out   initialised by this function (gm_file_init) and filled: format
 *         "hdf5", variant "MSC", the dataset inventory (name = last two path
 *         components, what = full path and row count, size = stored bytes),
 *         one gm_modeset per subcase (ascending subcase; modes ascending by
 *         mode number; points ascending by id), grids, notices.  The caller
 *         releases it with gm_file_free().  On error out is freed (empty).
 *   e     error detail on failure.
 *
 * Returns GMSS_OK, or
 *   GMSS_E_IO          missing / unreadable file (message names the path),
 *   GMSS_E_FORMAT      not HDF5, truncated HDF5, a file on which the HDF5
 *                      library crashed (in the checking child), no /NASTRAN group, a
 *                      required dataset or field missing, a domain id not in
 *                      DOMAINS, EIGENVECTOR rows not a whole number of modes
 *                      (messages name the dataset path and row),
 *   GMSS_E_NUMERIC     NaN or infinity in EIGENVALUE or EIGENVECTOR,
 *   GMSS_E_UNSUPPORTED two domains claiming the same subcase and mode,
 *   GMSS_E_NOTFOUND    o->subcase is not in the file,
 *   GMSS_E_LIMIT       a dataset larger than GM_MAX_* or than its storage,
 *                      the checking child over its time limit,
 *   GMSS_E_INTERNAL    the checking child crashed outside libhdf5 (a gmss
 *                      bug; the calling process is unaffected),
 *   GMSS_E_NOMEM.
 * Errors raised inside HDF5 carry HDF5's innermost message. */
int gm_h5msc_read(const char *path, const gm_read_opts *o, gm_file *out,
                  gm_err *e);

/* gmss's process-wide HDF5 lock (not recursive): held by gm_h5msc_read and
 * by the writers of io/h5msc_write.h for the whole call. */
void gm_h5_lock(void);
void gm_h5_unlock(void);

/* 1 unless GMSS_HDF5_ISOLATE=0 is set: reads are checked in a child. */
int gm_h5msc_isolated(void);

/* Does the buffer p[0..n) start an HDF5 file?  Looks for the 8-byte HDF5
 * signature at offset 0, 512, 1024, 2048, ... (an HDF5 user block) within
 * the n bytes given.  Returns 1 when found, 0 otherwise (also for p NULL). */
int gm_h5msc_sniff(const unsigned char *p, int64_t n);

#endif
