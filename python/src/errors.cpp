// Core's exceptions as Python's: ValueError for input that cannot be used
// (naming the file and the field), OSError for files that cannot be read or
// written. No core error reaches Python as a crash or a bare RuntimeError.
#include "python/src/bindings.h"

#include "core/formats/atomic_file.h"
#include "core/formats/gltf_io.h"
#include "core/formats/image_io.h"
#include "core/formats/mtl_io.h"

namespace shadelab::python {

void register_errors() {
    py::register_exception_translator([](std::exception_ptr error) {
        try {
            if (error) std::rethrow_exception(error);
        } catch (const PresetError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const GltfError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const MtlError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const LibraryError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const AtomicFileError& e) {
            PyErr_SetString(PyExc_OSError, e.what());
        } catch (const ImageIoError& e) {
            PyErr_SetString(PyExc_OSError, e.what());
        } catch (const std::filesystem::filesystem_error& e) {
            PyErr_SetString(PyExc_OSError, e.what());
        }
    });
}

}  // namespace shadelab::python
