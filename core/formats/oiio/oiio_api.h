/* The table of functions the OpenImageIO module (libshadelab_oiio.so) hands
 * the core, which loads it with dlopen() on the first use of a format that
 * needs it (docs/startup.md). Plain C types only: no OpenImageIO and no C++
 * type crosses, so the core is built without OpenImageIO's headers.
 *
 * Every function returns 1 on success and 0 on failure, with the message, the
 * file's name included, in error[0..error_size) (NUL-terminated, cut to fit). */
#pragma once

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SHADELAB_OIIO_API_VERSION 2

/* The sample types of shadelab_oiio_write's pixels. */
enum { SHADELAB_OIIO_UINT8 = 0, SHADELAB_OIIO_UINT16 = 1, SHADELAB_OIIO_FLOAT = 2 };

/* Gives storage for width * height * channels floats, or NULL. */
typedef float* (*shadelab_oiio_allocate)(void* context, int width, int height, int channels);
/* Receives a text attribute's bytes. */
typedef void (*shadelab_oiio_store)(void* context, const char* text, size_t size);

typedef struct ShadelabOiioApi {
    int version; /* SHADELAB_OIIO_API_VERSION */
    /* 1 when OpenImageIO has a writer for the name's extension; never fails. */
    int (*can_write)(const char* name);
    /* Writes RGB pixels of `type` to temp_path in the format `name`'s extension
     * names; `name` is the file the user asked for, for messages. preset_json and
     * color_space may be empty. color_space is OpenImageIO's oiio:ColorSpace for
     * integer types ("sRGB") and OpenEXR's colorInteropID for float types
     * ("lin_rec709_scene"), written with the Rec.709 chromaticities. */
    int (*write)(const char* name, const char* temp_path, int width, int height, int type, const void* pixels,
                 const char* preset_json, const char* color_space, char* error, size_t error_size);
    /* Reads any format as floats in the file's own scale, in the file's channels. */
    int (*read)(const char* name, shadelab_oiio_allocate allocate, void* context, char* error, size_t error_size);
    /* The string attribute `attribute` of the file, read by the reader its
     * extension (as written, with its dot) names: *found is 0 when the file has none. */
    int (*read_attribute)(const char* name, const char* extension, const char* attribute, int* found, shadelab_oiio_store store, void* context,
                          char* error, size_t error_size);
    /* The width in pixels of `text` (ASCII) at `size` in the font file `font`. */
    int (*text_width)(const char* text, int size, const char* font, int* width, char* error, size_t error_size);
    /* Draws ASCII `text` centred on (x, y) into packed RGB float pixels. */
    int (*draw_text)(float* pixels, int width, int height, int x, int y, const char* text, int size, const char* font,
                     const float color[3], char* error, size_t error_size);
    /* Writes `channels` float channels, named names[0..channels), to temp_path in
     * the format `name`'s extension names (OpenEXR keeps the names). Channel c's
     * sample at (x, y) is data[c][(y * width + x) * strides[c]], row 0 at the top:
     * the caller's images are read in place, a row at a time. */
    int (*write_channels)(const char* name, const char* temp_path, int width, int height, int channels,
                          const char* const* names, const float* const* data, const int* strides, const char* preset_json,
                          char* error, size_t error_size);
} ShadelabOiioApi;

/* The one symbol the module exports. */
#define SHADELAB_OIIO_ENTRY "shadelab_oiio_api"
typedef const ShadelabOiioApi* (*shadelab_oiio_entry)(void);

#ifdef __cplusplus
}
#endif
