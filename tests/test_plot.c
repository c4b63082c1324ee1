/* test_plot.c - figures drawn to PNG and PDF: image size, colours sampled at
 * data coordinates through the axes' own transform, page counts checked
 * with poppler, and failures that must leave no file behind.
 * Set HN_PLOT_OUT=dir to keep the sample PNGs and PDF for viewing. */
#include "testutil.h"
#include "testimage.h"
#include "reports/figures.h"
#include "reports/surface.h"
#include "model/internal.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define N 251                         /* 0..250 ms at 1 ms */
static char *const dir = hn_test_dir; /* testutil.h */

static void path_of(char *p, size_t n, const char *name)
{
    const char *keep = getenv("HN_PLOT_OUT");
    snprintf(p, n, "%s/%s", keep && *keep ? keep : dir, name);
}

/* ---- known data: band [-1, 1], model 0.5 on 100..130 and 170..200 ms ------ */
static double t_ms[N], lo[N], hi[N], model[N], err[N];

static void known_data(void)
{
    for (int i = 0; i < N; i++) {
        t_ms[i] = i;
        int band = i < 230; /* no corridor after 230 ms: the band must break */
        lo[i] = band ? -1.0 : NAN;
        hi[i] = band ? 1.0 : NAN;
        model[i] = ((i >= 100 && i <= 130) || (i >= 170 && i <= 200)) ? 0.5 : NAN;
        err[i] = isfinite(model[i]) ? 0.0 : NAN; /* inside: e = 0 */
    }
}

static hn_axes drawn[2];

static hn_fig_corridor_data known_figure(int synthetic)
{
    known_data();
    hn_fig_corridor_data d = {
        .time_ms = t_ms,
        .lo = lo,
        .hi = hi,
        .model = model,
        .error = err,
        .n = N,
        .channel = "Head angle rel. T1",
        .unit = "°",
        .case_label = "case 3",
        .footer = "model female35 · case 3 · input synthetic JARI-like (SYNTHETIC) · "
                  "corridors synthetic · headneck 0.1.0",
        .synthetic = synthetic,
        .axes_out = drawn,
    };
    return d;
}

/* ---- pixels --------------------------------------------------------------- */
typedef hn_test_image image;

static void expect_color(const image *im, double x_pt, double y_pt, hn_rgb c, const char *what)
{
    int r, g, b;
    hn_test_pixel(im, x_pt, y_pt, &r, &g, &b);
    if (!hn_test_color_close(r, g, b, c, 3))
        fail_msg("%s at (%.1f, %.1f) pt: pixel (%d, %d, %d), expected (%ld, %ld, %ld)", what, x_pt,
                 y_pt, r, g, b, lround(c.r * 255), lround(c.g * 255), lround(c.b * 255));
}

static void expect_data_color(const image *im, const hn_axes *ax, double x, double y, hn_rgb c,
                              const char *what)
{
    double dx, dy;
    hn_axes_to_device(ax, x, y, &dx, &dy);
    expect_color(im, dx, dy, c, what);
}

/* Pixels of colour c in a rectangle given in pt. */
static int count_color(const image *im, double x0, double y0, double x1, double y1, hn_rgb c)
{
    int n = 0;
    for (double y = y0; y < y1; y += 1.0 / im->px_per_pt)
        for (double x = x0; x < x1; x += 1.0 / im->px_per_pt) {
            int r, g, b;
            hn_test_pixel(im, x, y, &r, &g, &b);
            n += hn_test_color_close(r, g, b, c, 10);
        }
    return n;
}

/* ---- PNG ------------------------------------------------------------------ */
static void test_corridor_png_pixels(void **state)
{
    (void)state;
    hn_fig_corridor_data d = known_figure(1);
    char p[512];
    path_of(p, sizeof p, "corridor_known.png");
    const double dpi = 100.0;
    hn_status st = hn_png_render(p, 8.0, 4.0, dpi, hn_fig_corridor_fn, &d);
    if (st)
        fail_msg("render: %s", hn_last_error());
    image im = hn_test_image_load(p, dpi);
    assert_int_equal(im.w, 800);
    assert_int_equal(im.h, 400);

    const hn_axes *band = &drawn[0], *error = &drawn[1];
    assert_true(band->laid_out && error->laid_out);
    /* the transform maps the axis limits onto the plot area's edges */
    double dx, dy;
    hn_axes_to_device(band, band->x_lo, band->y_hi, &dx, &dy);
    assert_near(dx, band->px, 1e-9);
    assert_near(dy, band->py, 1e-9);
    assert_near(band->x_lo, 0.0, 0);
    assert_near(band->x_hi, 250.0, 0);
    assert_true(band->y_lo <= -1.0 && band->y_hi >= 1.0);

    expect_data_color(&im, band, 150, -0.3, HN_COLOR_CORRIDOR_FILL, "inside the band");
    expect_data_color(&im, band, 115, 0.5, HN_COLOR_MODEL, "on the model curve");
    expect_data_color(&im, band, 185, 0.5, HN_COLOR_MODEL, "on the model curve");
    /* where the model is NaN no line is drawn (the gap breaks it): the band shows */
    expect_data_color(&im, band, 150, 0.5, HN_COLOR_CORRIDOR_FILL, "model NaN gap");
    expect_data_color(&im, band, 50, 0.5, HN_COLOR_CORRIDOR_FILL, "before the model");
    /* where the corridor is NaN the band stops: plot background */
    expect_data_color(&im, band, 240, -0.3, HN_COLOR_BACKGROUND, "corridor NaN gap");
    /* outside the plot area: below the frame, between two x tick labels */
    expect_data_color(&im, band, 125, band->y_lo - 0.04 * (band->y_hi - band->y_lo),
                      HN_COLOR_BACKGROUND, "below the plot area");
    expect_color(&im, error->px + error->pw + 4.0, error->py + error->ph / 2, HN_COLOR_BACKGROUND,
                 "right of the error panel");
    /* error panel: e(t) = 0 drawn over the zero line while the model exists */
    expect_data_color(&im, error, 115, 0.0, HN_COLOR_ERROR, "on the error curve");
    double off = hn_ticks_value(&error->yt, 0) + error->yt.step / 2; /* between grid lines */
    expect_data_color(&im, error, 175, off, HN_COLOR_BACKGROUND, "error panel, off the curve");
    /* the two panels do not overlap, and both lie inside the figure */
    assert_true(band->px + band->pw < error->box_x);
    assert_true(error->px + error->pw <= 8.0 * 72.0);
    assert_true(band->py + band->ph < 4.0 * 72.0);

    /* the SYNTHETIC DATA marker: red pixels in the top right corner */
    int red = count_color(&im, 8.0 * 72 - 150, 0, 8.0 * 72, 30, HN_COLOR_SYNTHETIC);
    assert_true(red > 50);
    cairo_surface_destroy(im.s);

    d = known_figure(0);
    path_of(p, sizeof p, "corridor_known_real.png");
    assert_int_equal(hn_png_render(p, 8.0, 4.0, dpi, hn_fig_corridor_fn, &d), HN_OK);
    im = hn_test_image_load(p, dpi);
    assert_int_equal(count_color(&im, 8.0 * 72 - 150, 0, 8.0 * 72, 30, HN_COLOR_SYNTHETIC), 0);
    cairo_surface_destroy(im.s);
}

/* The same figure at another DPI: same layout in pt, size in px follows. */
static void test_png_size_follows_dpi(void **state)
{
    (void)state;
    hn_fig_corridor_data d = known_figure(0);
    char p[512];
    path_of(p, sizeof p, "corridor_150dpi.png");
    assert_int_equal(hn_png_render(p, 6.0, 3.5, 150.0, hn_fig_corridor_fn, &d), HN_OK);
    image im = hn_test_image_load(p, 150.0);
    assert_int_equal(im.w, 900);
    assert_int_equal(im.h, 525);
    expect_data_color(&im, &drawn[0], 185, 0.5, HN_COLOR_MODEL, "model at 150 dpi");
    expect_data_color(&im, &drawn[0], 150, -0.3, HN_COLOR_CORRIDOR_FILL, "band at 150 dpi");
    cairo_surface_destroy(im.s);
    assert_int_equal(hn_png_render(p, 0.0, 3.0, 100.0, hn_fig_corridor_fn, &d), HN_ERR_ARG);
    assert_int_equal(hn_png_render(p, 6.0, 3.0, 1e6, hn_fig_corridor_fn, &d), HN_ERR_ARG);
}

/* Pango markup is interpreted (not shown literally) and text scales with size. */
static void test_text_markup_measured(void **state)
{
    (void)state;
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 10, 10);
    cairo_t *cr = cairo_create(s);
    hn_font f = {10.0, 0}, f2 = {20.0, 0};
    double w1, h1, w2, h2, wl, hl;
    hn_text_size(cr, "ε<sub>T</sub> (°)", f, &w1, &h1);
    hn_text_size(cr, "ε&lt;sub&gt;T&lt;/sub&gt; (°)", f, &wl, &hl);
    hn_text_size(cr, "ε<sub>T</sub> (°)", f2, &w2, &h2);
    assert_true(w1 > 5.0 && w1 < wl / 2);
    assert_near(w2 / w1, 2.0, 0.1);
    assert_near(h2 / h1, 2.0, 0.1);
    /* a line height a little above the font size, as for any sans face */
    assert_true(h1 > 10.0 && h1 < 14.0);
    cairo_destroy(cr);
    cairo_surface_destroy(s);
}

/* Category labels too long for their slot wrap onto more lines, and the
 * plot gives up exactly the height they take; short ones stay on one line. */
static void test_category_labels_wrap(void **state)
{
    (void)state;
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 10, 10);
    cairo_t *cr = cairo_create(s);
    static const char *const shortl[3] = {"a", "b", "c"};
    static const char *const longl[3] = {"Head retraction rel. T1 (x)", "C5–C6 segmental angle",
                                         "b"};
    const double v[2] = {0.0, 1.0};
    hn_axes a, b;
    hn_axes_init(&a, 0, 0, 240, 200);
    hn_axes_init(&b, 0, 0, 240, 200);
    hn_axes_set_categories(&a, shortl, 3);
    hn_axes_set_categories(&b, longl, 3);
    hn_axes_include_y(&a, v, 2);
    hn_axes_include_y(&b, v, 2);
    assert_int_equal(hn_axes_layout(&a, cr), HN_OK);
    assert_int_equal(hn_axes_layout(&b, cr), HN_OK);
    double tw, th;
    hn_text_size(cr, "0", (hn_font){HN_FONT_TICK, 0}, &tw, &th);
    assert_near(a.cat_label_h, th, 1e-9); /* one line */
    /* ~75 pt slots: "Head retraction rel. T1 (x)" needs at least two lines */
    double lw, lh;
    hn_text_size(cr, longl[0], (hn_font){HN_FONT_TICK, 0}, &lw, &lh);
    assert_true(lw > b.cat_wrap_w);
    assert_true(b.cat_wrap_w > 0 && b.cat_wrap_w <= b.pw / 3);
    assert_true(b.cat_label_h >= 2 * th - 0.5);
    assert_true(b.cat_label_h <= ceil(lw / b.cat_wrap_w + 1) * th + 0.5);
    assert_near(a.ph - b.ph, b.cat_label_h - th, 1e-9);
    cairo_destroy(cr);
    cairo_surface_destroy(s);
}

/* Narrow panels thin their x ticks until the labels fit between them. */
static void test_axes_thin_ticks(void **state)
{
    (void)state;
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 10, 10);
    cairo_t *cr = cairo_create(s);
    const double widths[3] = {90.0, 160.0, 500.0};
    int counts[3];
    for (int k = 0; k < 3; k++) {
        hn_axes ax;
        hn_axes_init(&ax, 0, 0, widths[k], 150);
        hn_axes_set_labels(&ax, "t", "time (ms)", "force (N)");
        hn_axes_fix_x(&ax, 0, 12345.0);
        const double y[2] = {-3, 3};
        hn_axes_include_y(&ax, y, 2);
        assert_int_equal(hn_axes_layout(&ax, cr), HN_OK);
        double spacing = ax.pw * ax.xt.step / (ax.x_hi - ax.x_lo), wmax = 0;
        counts[k] = 0;
        for (int i = 0; i < ax.xt.count; i++) {
            double v = hn_ticks_value(&ax.xt, i), w, h;
            if (v < ax.x_lo || v > ax.x_hi)
                continue;
            char buf[64];
            hn_ticks_format(&ax.xt, v, buf, sizeof buf);
            hn_text_size(cr, buf, (hn_font){HN_FONT_TICK, 0}, &w, &h);
            wmax = fmax(wmax, w);
            counts[k]++;
        }
        if (wmax >= spacing)
            fail_msg("%.0f pt panel: labels %.1f pt wide, %.1f pt apart", widths[k], wmax, spacing);
        assert_true(ax.px > 0 && ax.px + ax.pw <= widths[k]);
    }
    assert_true(counts[0] < counts[2]);
    /* a panel too small for its labels is an error, not a mess */
    hn_axes ax;
    hn_axes_init(&ax, 0, 0, 40, 20);
    hn_axes_set_labels(&ax, "tiny", "x", "y");
    assert_int_equal(hn_axes_layout(&ax, cr), HN_ERR_ARG);
    cairo_destroy(cr);
    cairo_surface_destroy(s);
}

/* ---- sub- and superscripts ------------------------------------------------ */
/* "T" on the left half, "<sub>T</sub>" on the right half, same font. */
#define SCRIPT_W_IN 1.5
#define SCRIPT_H_IN 1.0
static const hn_font SCRIPT_FONT = {24.0, 0};

static hn_status script_figure(cairo_t *cr, double w, double h, void *user_data)
{
    (void)user_data;
    hn_text_draw(cr, "T", SCRIPT_FONT, HN_COLOR_TEXT, w / 4, h / 2, HN_ANCHOR_CENTER, 0.0);
    hn_text_draw(cr, "<sub>T</sub>", SCRIPT_FONT, HN_COLOR_TEXT, 3 * w / 4, h / 2, HN_ANCHOR_CENTER,
                 0.0);
    return HN_OK;
}

/* Dark pixels (ink) in the columns [x0, x1) px, and their rows' extent. */
static int ink(const image *im, int x0, int x1, int *rows)
{
    int n = 0, top = im->h, bottom = -1;
    for (int y = 0; y < im->h; y++)
        for (int x = x0; x < x1; x++) {
            uint32_t v = *(const uint32_t *)(im->data + (size_t)y * im->stride + 4 * (size_t)x);
            int r = (v >> 16) & 255, g = (v >> 8) & 255, b = v & 255;
            if (r + g + b < 3 * 128) {
                n++;
                top = y < top ? y : top;
                bottom = y > bottom ? y : bottom;
            }
        }
    *rows = bottom >= top ? bottom - top + 1 : 0;
    return n;
}

/* Pango 1.50 drew its own <sub> larger than the text under the scaled
 * matrix of a PNG; plot.c rewrites it into a 70 % span. The subscript's
 * ink must be about 0.7² of the plain letter's, and its box narrower. */
static void test_subscript_smaller_in_png(void **state)
{
    (void)state;
    char p[512];
    path_of(p, sizeof p, "subscript.png");
    const double dpi = 300.0;
    assert_int_equal(hn_png_render(p, SCRIPT_W_IN, SCRIPT_H_IN, dpi, script_figure, NULL), HN_OK);
    image im = hn_test_image_load(p, dpi);
    assert_int_equal(im.w, 450);
    assert_int_equal(im.h, 300);
    int rows_plain, rows_sub;
    int plain = ink(&im, 0, im.w / 2, &rows_plain), sub = ink(&im, im.w / 2, im.w, &rows_sub);
    double ratio = (double)sub / plain, hratio = (double)rows_sub / rows_plain;
    print_message("  ink: T %d px (%d rows), <sub>T</sub> %d px (%d rows): ratio %.3f, "
                  "height ratio %.3f\n",
                  plain, rows_plain, sub, rows_sub, ratio, hratio);
    /* a 24 pt T at 300 dpi is about 70 px tall: the letter was drawn */
    assert_true(rows_plain > 50 && rows_plain < 100);
    assert_true(sub > 0);
    assert_true(ratio < 0.7);
    assert_true(hratio < 0.8);
    cairo_surface_destroy(im.s);

    /* measured boxes agree: the subscript's is narrower (70 %) */
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 10, 10);
    cairo_t *cr = cairo_create(s);
    double wt, ht, ws, hs;
    hn_text_size(cr, "T", SCRIPT_FONT, &wt, &ht);
    hn_text_size(cr, "<sub>T</sub>", SCRIPT_FONT, &ws, &hs);
    print_message("  widths: T %.2f pt, <sub>T</sub> %.2f pt (%.3f)\n", wt, ws, ws / wt);
    assert_true(ws < 0.8 * wt);
    assert_near(ws / wt, 0.7, 0.05);
    /* and the same under a scaled matrix, as in a PNG */
    cairo_scale(cr, dpi / 72.0, dpi / 72.0);
    double wt2, ht2, ws2, hs2;
    hn_text_size(cr, "T", SCRIPT_FONT, &wt2, &ht2);
    hn_text_size(cr, "<sub>T</sub>", SCRIPT_FONT, &ws2, &hs2);
    assert_near(wt2, wt, 0.05 * wt);
    assert_near(ws2, ws, 0.05 * ws);
    cairo_destroy(cr);
    cairo_surface_destroy(s);
}

/* ---- footer --------------------------------------------------------------- */
static const char *LONG_FOOTER =
    "model female35 (/work/models/female35.yaml) · case 3 · load case jari_synthetic "
    "(/work/models/loadcases/jari_synthetic.yaml) · input /work/models/inputs/"
    "jari_synthetic_t1.csv [SYNTHETIC] · corridors /work/models/corridors/"
    "jari_synthetic_corridors.csv [SYNTHETIC] · headneck 0.1.0 · page 12 of 20";

typedef struct footer_probe {
    const char *footer;
    double footer_h, one_line_h, y0, y1;
} footer_probe;

static hn_status footer_figure(cairo_t *cr, double w, double h, void *user_data)
{
    footer_probe *f = user_data;
    f->one_line_h = hn_footer_height(cr);
    f->footer_h = hn_footer_draw(cr, f->footer, w, h);
    hn_figure_frame(cr, w, h, "Title", f->footer, 0, &f->y0, &f->y1);
    return HN_OK;
}

/* A footer wraps to a second line (not cut to one): it takes more height,
 * and the frame leaves the panels less. */
static void test_footer_wraps(void **state)
{
    (void)state;
    assert_true(strlen(LONG_FOOTER) > 280 && strlen(LONG_FOOTER) < 330);
    footer_probe lng = {.footer = LONG_FOOTER}, shrt = {.footer = "model female35 · case 3"};
    char p[512];
    path_of(p, sizeof p, "footer_long.png");
    assert_int_equal(hn_png_render(p, 8.0, 4.0, 100.0, footer_figure, &lng), HN_OK);
    path_of(p, sizeof p, "footer_short.png");
    assert_int_equal(hn_png_render(p, 8.0, 4.0, 100.0, footer_figure, &shrt), HN_OK);
    print_message("  footer: one line %.2f pt, short %.2f pt, long %.2f pt; panel bottom "
                  "%.2f vs %.2f pt\n",
                  shrt.one_line_h, shrt.footer_h, lng.footer_h, shrt.y1, lng.y1);
    assert_near(shrt.footer_h, shrt.one_line_h, 1e-9);
    assert_true(lng.footer_h > lng.one_line_h + 0.8 * HN_FONT_FOOTER); /* a second line */
    assert_true(lng.footer_h < lng.one_line_h + 2.5 * HN_FONT_FOOTER); /* not a third */
    assert_near(shrt.y0, lng.y0, 1e-9);                                /* same top */
    assert_near(shrt.y1 - lng.y1, lng.footer_h - shrt.footer_h, 1e-9); /* less below */
    assert_true(lng.y1 < shrt.y1);

    /* three times as long: still two lines (the rest ellipsized) */
    char huge[1200];
    snprintf(huge, sizeof huge, "%s · %s · %s", LONG_FOOTER, LONG_FOOTER, LONG_FOOTER);
    footer_probe hg = {.footer = huge};
    path_of(p, sizeof p, "footer_huge.png");
    assert_int_equal(hn_png_render(p, 8.0, 4.0, 100.0, footer_figure, &hg), HN_OK);
    assert_near(hg.footer_h, lng.footer_h, 1e-9);
}

/* A title wider than the page (beside the SYNTHETIC marker) wraps onto a
 * second line and the panels start below it (it ran off the page and over
 * the marker on one line). */
typedef struct title_probe {
    const char *title;
    double y0, y1;
} title_probe;

static hn_status title_figure(cairo_t *cr, double w, double h, void *user_data)
{
    title_probe *t = user_data;
    hn_figure_frame(cr, w, h, t->title, "footer", 1, &t->y0, &t->y1);
    return HN_OK;
}

static void test_long_title_wraps(void **state)
{
    (void)state;
    title_probe shrt = {.title = "NIC and Nkm · jari_synthetic"},
                lng = {.title = "NIC (UNECE GTR 7, window 0-150 ms, rule E: the lowest head "
                                "x relative to T1, capped at 150 ms) and Nkm (Schmitt et al. "
                                "2002, intercepts of each model) of every model · jari_synthetic "
                                "· the synthetic JARI-like pulse"};
    char p[512];
    path_of(p, sizeof p, "title_short.png");
    assert_int_equal(hn_png_render(p, 11.69, 8.27, 72.0, title_figure, &shrt), HN_OK);
    path_of(p, sizeof p, "title_long.png");
    assert_int_equal(hn_png_render(p, 11.69, 8.27, 72.0, title_figure, &lng), HN_OK);
    print_message("  panels from %.1f pt under a short title, %.1f pt under a long one\n", shrt.y0,
                  lng.y0);
    assert_true(lng.y0 > shrt.y0 + 0.8 * HN_FONT_TITLE); /* a second line */
    assert_near(shrt.y1, lng.y1, 1e-9);
}

/* ---- PDF ------------------------------------------------------------------ */
static const char *const cases[5] = {"case 1", "case 2", "case 3", "case 4", "case 5"};
static const char *const metrics[2] = {"ε<sub>T</sub> (mm/ms)", "ε<sub>R</sub> (°/ms)"};
static const double eps_values[10] = {0.42, 0.31, 0.37, 0.28, 0.19, 0.12, 0.40, 0.35, 0.52, 0.44};

static hn_fig_bars_data bars_figure(void)
{
    hn_fig_bars_data b = {
        .title = "Corridor errors ε<sub>T</sub>, ε<sub>R</sub> per case (Eq. 1–2)",
        .y_label = "error per unit time",
        .ngroups = 5,
        .nseries = 2,
        .group_label = cases,
        .series_label = metrics,
        .value = eps_values,
        .best_group = 2,
        .footer = "model female35 · input synthetic JARI-like (SYNTHETIC) · headneck 0.1.0",
        .synthetic = 1,
    };
    return b;
}

static hn_status table_page(cairo_t *cr, double w, double h, void *user_data)
{
    (void)user_data;
    double y0, y1;
    hn_figure_frame(cr, w, h, "Summary", "headneck 0.1.0 · test page", 1, &y0, &y1);
    const char *cells[] = {"case",
                           "ε<sub>T</sub> (mm/ms)",
                           "ε<sub>R</sub> (°/ms)",
                           "S",
                           "1",
                           "0.42",
                           "0.31",
                           "1.93",
                           "3",
                           "0.19",
                           "0.12",
                           "0.88",
                           "5",
                           "0.52",
                           "−0.44",
                           "2.10"};
    double th = hn_table_draw(cr, 40, y0 + 10, w - 80, cells, 4, 4, 9.0);
    assert_true(th > 4 * 9.0);
    double bh = hn_text_block(cr,
                              "Corridors are <b>synthetic</b>: a virtual population of the "
                              "model, labelled so everywhere. Angles in degrees (°), "
                              "relative to T1; ε<sub>T</sub> and ε<sub>R</sub> per Eq. (1)–(2).",
                              (hn_font){9.0, 0}, HN_COLOR_TEXT, 40, y0 + 20 + th, 200);
    assert_true(bh > 2 * 9.0); /* wrapped onto several lines at 200 pt */
    return HN_OK;
}

/* The files beside path named after it as the output writer names its
 * temporaries: path.XXXXXX.tmp. */
static int temporaries_of(const char *path)
{
    char out[4096];
    hn_test_run(out, sizeof out,
                "ls -a \"$(dirname '%s')\" | grep -c \"^$(basename '%s')"
                "\\.[A-Za-z0-9]\\{6\\}\\.tmp$\"",
                path, path);
    return atoi(out);
}

static void test_pdf_three_pages(void **state)
{
    (void)state;
    hn_fig_corridor_data d = known_figure(1);
    hn_fig_bars_data b = bars_figure();
    char p[512], out[4096];
    path_of(p, sizeof p, "report.pdf");
    hn_pdf *pdf;
    assert_int_equal(hn_pdf_begin(p, &pdf), HN_OK);
    assert_int_equal(hn_pdf_figure(pdf, hn_fig_corridor_fn, &d), HN_OK);
    assert_int_equal(hn_pdf_figure(pdf, hn_fig_bars_fn, &b), HN_OK);
    cairo_t *cr;
    double w, h;
    assert_int_equal(hn_pdf_page(pdf, &cr, &w, &h), HN_OK); /* a page drawn by hand */
    assert_near(w, 841.89, 0.01);
    assert_near(h, 595.28, 0.01);
    assert_int_equal(table_page(cr, w, h, NULL), HN_OK);
    assert_int_equal(hn_pdf_page_count(pdf), 3);
    /* not in place until the end: written to one temporary, NAME.XXXXXX.tmp */
    assert_false(hn_test_exists(p));
    assert_int_equal(temporaries_of(p), 1);
    if (hn_pdf_end(pdf))
        fail_msg("end: %s", hn_last_error());
    assert_true(hn_test_exists(p));
    assert_int_equal(temporaries_of(p), 0);

    assert_int_equal(hn_test_run(out, sizeof out, "pdfinfo '%s'", p), 0);
    const char *pages = strstr(out, "Pages:");
    assert_non_null(pages);
    int npages = 0;
    assert_int_equal(sscanf(pages, "Pages: %d", &npages), 1);
    assert_int_equal(npages, 3);
    assert_non_null(strstr(out, "841.89 x 595.276")); /* A4 landscape, pt */
    char prefix[600];
    snprintf(prefix, sizeof prefix, "%s/page", dir);
    assert_int_equal(hn_test_run(out, sizeof out, "pdftoppm -png -r 30 '%s' '%s'", p, prefix), 0);
    for (int i = 1; i <= 3; i++) {
        char png[700];
        snprintf(png, sizeof png, "%s-%d.png", prefix, i);
        if (!hn_test_exists(png))
            fail_msg("pdftoppm did not render page %d (%s): %s", i, png, out);
    }
    /* the text is real text: the page mentions the synthetic marker */
    assert_int_equal(hn_test_run(out, sizeof out, "pdftotext -f 1 -l 1 '%s' -", p), 0);
    assert_non_null(strstr(out, "SYNTHETIC DATA"));
    assert_non_null(strstr(out, "Head angle rel. T1"));
}

static void test_unwritable_path(void **state)
{
    (void)state;
    hn_pdf *pdf = (hn_pdf *)1;
    assert_int_equal(hn_pdf_begin("/nonexistent/x.pdf", &pdf), HN_ERR_IO);
    assert_null(pdf);
    const char *msg = hn_last_error();
    if (!strstr(msg, "/nonexistent/x.pdf") || !strstr(msg, "No such file"))
        fail_msg("message '%s' should name the path and the reason", msg);
    assert_false(hn_test_exists("/nonexistent/x.pdf"));

    hn_fig_corridor_data d = known_figure(0);
    assert_int_equal(hn_png_render("/nonexistent/y.png", 4, 3, 72, hn_fig_corridor_fn, &d),
                     HN_ERR_IO);
    assert_non_null(strstr(hn_last_error(), "/nonexistent/y.png"));
    /* a directory is refused as an output, named, and stays a directory */
    char p[512];
    snprintf(p, sizeof p, "%s/sub", dir);
    assert_int_equal(hn_test_run(NULL, 0, "mkdir -p '%s/sub'", dir), 0);
    assert_int_equal(hn_png_render(p, 4, 3, 72, hn_fig_corridor_fn, &d), HN_ERR_ARG);
    assert_non_null(strstr(hn_last_error(), p));
    assert_non_null(strstr(hn_last_error(), "a folder"));
    assert_int_equal(hn_test_run(NULL, 0, "rmdir '%s/sub'", dir), 0);
}

static hn_status failing_figure(cairo_t *cr, double w, double h, void *user_data)
{
    (void)cr;
    (void)w;
    (void)h;
    (void)user_data;
    return hn_error(HN_ERR_INVALID, "boom: channel 'head_x_mm' missing");
}

static hn_status unbalanced_figure(cairo_t *cr, double w, double h, void *user_data)
{
    (void)w;
    (void)h;
    (void)user_data;
    cairo_restore(cr); /* no matching save: cairo's status becomes sticky */
    return HN_OK;
}

static void test_failure_leaves_nothing(void **state)
{
    (void)state;
    char sub[400], p[512];
    snprintf(sub, sizeof sub, "%s/fail", dir);
    assert_int_equal(hn_test_run(NULL, 0, "mkdir -p '%s'", sub), 0);
    hn_fig_corridor_data d = known_figure(0);

    /* a figure that fails on page 2 */
    snprintf(p, sizeof p, "%s/report.pdf", sub);
    hn_pdf *pdf;
    assert_int_equal(hn_pdf_begin(p, &pdf), HN_OK);
    assert_int_equal(hn_pdf_figure(pdf, hn_fig_corridor_fn, &d), HN_OK);
    assert_int_equal(hn_pdf_figure(pdf, failing_figure, NULL), HN_ERR_INVALID);
    cairo_t *cr;
    assert_int_equal(hn_pdf_page(pdf, &cr, NULL, NULL), HN_ERR_INVALID); /* stays failed */
    assert_null(cr);
    assert_int_equal(hn_pdf_end(pdf), HN_ERR_INVALID);
    const char *msg = hn_last_error();
    if (!strstr(msg, "boom") || !strstr(msg, p) || !strstr(msg, "page 2"))
        fail_msg("message '%s' should give the file, the page and the figure's reason", msg);
    assert_int_equal(hn_test_dir_count(sub), 0);

    /* a cairo error inside a page: caught by the page's status check */
    assert_int_equal(hn_pdf_begin(p, &pdf), HN_OK);
    assert_int_equal(hn_pdf_figure(pdf, unbalanced_figure, NULL), HN_OK);
    assert_int_not_equal(hn_pdf_end(pdf), HN_OK);
    assert_non_null(strstr(hn_last_error(), "cairo"));
    assert_int_equal(hn_test_dir_count(sub), 0);

    /* an aborted document and an empty one */
    assert_int_equal(hn_pdf_begin(p, &pdf), HN_OK);
    assert_int_equal(hn_pdf_figure(pdf, hn_fig_corridor_fn, &d), HN_OK);
    hn_pdf_abort(pdf);
    assert_int_equal(hn_test_dir_count(sub), 0);
    assert_int_equal(hn_pdf_begin(p, &pdf), HN_OK);
    assert_int_equal(hn_pdf_end(pdf), HN_ERR_ARG);
    assert_int_equal(hn_test_dir_count(sub), 0);

    /* PNG: failing figure, and a cairo error */
    snprintf(p, sizeof p, "%s/fig.png", sub);
    assert_int_equal(hn_png_render(p, 4, 3, 72, failing_figure, NULL), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "boom"));
    assert_int_equal(hn_png_render(p, 4, 3, 72, unbalanced_figure, NULL), HN_ERR_IO);
    assert_int_equal(hn_test_dir_count(sub), 0);

    /* a bad figure input is reported, not drawn */
    hn_fig_corridor_data bad = d;
    bad.n = 1;
    assert_int_equal(hn_png_render(p, 4, 3, 72, hn_fig_corridor_fn, &bad), HN_ERR_ARG);
    assert_int_equal(hn_test_dir_count(sub), 0);
}

/* A realistic-looking sample for viewing (kept when HN_PLOT_OUT is set). */
static void test_sample_figures(void **state)
{
    (void)state;
    static double t[N], l[N], u[N], mu[N], m[N], e[N];
    for (int i = 0; i < N; i++) {
        t[i] = i;
        double s = i < 40 ? 0 : (i - 40) / 120.0;
        double base = 70.0 * (s > 1 ? 1 : s * s * (3 - 2 * s)) - 8.0;
        l[i] = base - 6.0 - 4.0 * (s > 1 ? 1 : s);
        u[i] = base + 6.0 + 4.0 * (s > 1 ? 1 : s);
        mu[i] = (l[i] + u[i]) / 2;
        m[i] = 78.0 * (s > 1 ? 1 : s * s * (3 - 2 * s)) - 8.0 - 3.0 * sin(i / 15.0);
        double c = m[i] < l[i] ? l[i] : m[i] > u[i] ? u[i] : m[i];
        e[i] = m[i] - c;
    }
    hn_fig_corridor_data d = {
        .time_ms = t,
        .lo = l,
        .hi = u,
        .mean = mu,
        .model = m,
        .error = e,
        .n = N,
        .channel = "Head angle rel. T1",
        .unit = "°",
        .case_label = "case 3",
        .corridor_label = "corridor (synthetic)",
        .footer = "model female35 · case 3 · input synthetic JARI-like (SYNTHETIC) · corridors "
                  "synthetic virtual population (SYNTHETIC) · headneck 0.1.0",
        .synthetic = 1,
    };
    char p[512];
    path_of(p, sizeof p, "sample_corridor.png");
    assert_int_equal(hn_png_render(p, 8.0, 4.0, 100.0, hn_fig_corridor_fn, &d), HN_OK);
    hn_fig_bars_data b = bars_figure();
    path_of(p, sizeof p, "sample_bars.png");
    assert_int_equal(hn_png_render(p, 6.0, 3.5, 100.0, hn_fig_bars_fn, &b), HN_OK);
    path_of(p, sizeof p, "sample_table.png");
    assert_int_equal(hn_png_render(p, 6.0, 3.0, 100.0, table_page, NULL), HN_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_corridor_png_pixels),
        cmocka_unit_test(test_png_size_follows_dpi),
        cmocka_unit_test(test_text_markup_measured),
        cmocka_unit_test(test_subscript_smaller_in_png),
        cmocka_unit_test(test_footer_wraps),
        cmocka_unit_test(test_long_title_wraps),
        cmocka_unit_test(test_category_labels_wrap),
        cmocka_unit_test(test_axes_thin_ticks),
        cmocka_unit_test(test_pdf_three_pages),
        cmocka_unit_test(test_unwritable_path),
        cmocka_unit_test(test_failure_leaves_nothing),
        cmocka_unit_test(test_sample_figures),
    };
    return cmocka_run_group_tests(tests, hn_test_dir_setup, hn_test_dir_teardown);
}
