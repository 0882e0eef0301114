/* The library's version, from the registry's STC_VERSION_* (stc_types.h, via stc_tmdi.h), and the
 * ABI check of a caller compiled against some version of the headers. */
#include "stc_fields.h"
#include "stc_internal.h"

const char *StC_Version(void) { return STC_VERSION_STRING; }

int StC_CheckABI(int version_major, int version_minor, int n_types, const size_t *sizes, char *msg)
{
    stc_clear(msg);
    /* a breaking change moves the major version, or the minor one while the major is 0 */
    if (version_major != STC_VERSION_MAJOR || (STC_VERSION_MAJOR == 0 && version_minor != STC_VERSION_MINOR))
        return stc_fail(msg, STC_FATAL, "StC_CheckABI: the caller was built for stc_tmdi %d.%d, the "
                        "library is %s; rebuild the caller against this library's headers",
                        version_major, version_minor, STC_VERSION_STRING);
    if (n_types != STC_N_TYPES || !sizes)
        return stc_fail(msg, STC_FATAL, "StC_CheckABI: the caller knows %d structs, the library %d; "
                        "rebuild the caller against this library's headers", sizes ? n_types : 0,
                        STC_N_TYPES);
    const size_t own[STC_N_TYPES] = STC_ABI_SIZES;
#define NAME(type) #type,
    const char *const names[STC_N_TYPES] = {STC_ABI_TYPES(NAME)};
#undef NAME
    for (int k = 0; k < STC_N_TYPES; ++k)
        if (sizes[k] != own[k])
            return stc_fail(msg, STC_FATAL, "StC_CheckABI: %s is %zu bytes in the caller, %zu in the "
                            "library %s; rebuild the caller against this library's headers", names[k],
                            sizes[k], own[k], STC_VERSION_STRING);
    return STC_OK;
}
