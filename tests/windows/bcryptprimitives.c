/* TEST-ONLY shim, never shipped: Wine 8 has no bcryptprimitives.dll, which Rust's standard
 * library imports for ProcessPrng (present on Windows 10 and later). The Wine tests
 * (tests/test_windows.py) build this DLL and place it beside the test program only, so
 * that the shipped boomsim.exe and FMU DLLs load unchanged. ProcessPrng fills the buffer
 * from RtlGenRandom (advapi32's SystemFunction036), which Wine has; like Windows' own, it
 * reports success. */
#include <windows.h>
#include <ntsecapi.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x10000000 ? 0x10000000 : (ULONG)length;
        if (!RtlGenRandom(data, chunk)) {
            return FALSE;
        }
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
