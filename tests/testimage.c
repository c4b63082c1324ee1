/* testimage.c - see testimage.h. */
#include "testimage.h"
#include "testutil.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

hn_test_image hn_test_image_load(const char *path, double dpi)
{
    hn_test_image im;
    im.s = cairo_image_surface_create_from_png(path);
    assert_int_equal(cairo_surface_status(im.s), CAIRO_STATUS_SUCCESS);
    cairo_surface_flush(im.s);
    im.w = cairo_image_surface_get_width(im.s);
    im.h = cairo_image_surface_get_height(im.s);
    im.stride = cairo_image_surface_get_stride(im.s);
    im.data = cairo_image_surface_get_data(im.s);
    im.px_per_pt = dpi / 72.0;
    return im;
}

void hn_test_pixel(const hn_test_image *im, double x_pt, double y_pt, int *r, int *g, int *b)
{
    int x = (int)floor(x_pt * im->px_per_pt), y = (int)floor(y_pt * im->px_per_pt);
    assert_in_range(x, 0, im->w - 1);
    assert_in_range(y, 0, im->h - 1);
    uint32_t v = *(const uint32_t *)(im->data + (size_t)y * im->stride + 4 * (size_t)x);
    *r = (v >> 16) & 255;
    *g = (v >> 8) & 255;
    *b = v & 255;
}

int hn_test_color_close(int r, int g, int b, hn_rgb c, int tol)
{
    return abs(r - (int)lround(c.r * 255)) <= tol && abs(g - (int)lround(c.g * 255)) <= tol &&
           abs(b - (int)lround(c.b * 255)) <= tol;
}
