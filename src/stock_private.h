/* stock_private.h - what the three stages of the rolling stock share inside
 * the library: a vehicle read from its YAML (vehicle.c), the files of the
 * stock found and read once (stock.c), for the trains built of them (train.c). */
#ifndef TRAINSIM_STOCK_PRIVATE_H
#define TRAINSIM_STOCK_PRIVATE_H

#include "internal.h"

/** The vehicle of node @r of document @d into *@v (zeroed by the caller,
 * its file already set), every field checked; @id_is_file: the id must be
 * the file's name without its extension (a vehicle file, not a vehicle of
 * a train file).  Errors are placed in @d's file.  On failure *@v may hold
 * tables: free it with ts_vehicle_free (vehicle.c). */
enum ts_status ts_vehicle_read(const struct ts_ydoc *d, const struct ts_ynode *r, int id_is_file,
			       struct ts_vehicle *v, struct ts_err *e);

/** Whether @s names a file rather than a vehicle id: a vehicle id holds
 * neither '/' nor '.', so a '/' or an ending .yaml, .yml or .json tells
 * (stock.c). */
int ts_stock_is_path(const char *s);

/** The file at @path, read on first use: a vehicle, or with @any also a
 * train file (one with `consist:`, or railtoolkit or OSRD rolling stock);
 * @by_id: found as DIR/ID.yaml, which is read as a vehicle whatever it
 * holds.  On success *@v or *@t is set (owned by the stock).  *@at_path
 * says that an error is about the path, for the caller to place; the
 * others are placed in the file (stock.c). */
enum ts_status ts_stock_file(struct ts_stock *s, const char *path, int any, int by_id,
			     struct ts_vehicle **v, struct ts_train **t, int *at_path,
			     struct ts_err *e);

/** The vehicle @id (or a vehicle file's path) into *@out, owned by the
 * stock; *@at_path as for ts_stock_file, and set for an id that no
 * directory holds (stock.c). */
enum ts_status ts_stock_lookup(struct ts_stock *s, const char *id, const struct ts_vehicle **out,
			       int *at_path, struct ts_err *e);

#endif
