/*
 * bcryptprimitives_stub.c: a TEST-ONLY stand-in for Windows'
 * bcryptprimitives.dll, which Wine 8.0 (Debian bookworm) lacks. Rust's std
 * imports ProcessPrng from it (for HashMap's random keys); real Windows 10 and
 * later have it. This stand-in forwards ProcessPrng to advapi32's
 * SystemFunction036 (RtlGenRandom). tests/python/test_win64.py builds it
 * with x86_64-w64-mingw32-gcc next to the test host; it is never shipped in
 * an FMU.
 */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x40000000 ? 0x40000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk))
            return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
