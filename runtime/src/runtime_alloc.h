// runtime_alloc.h: the runtime's one path to memory: the caller's seam_allocator, or malloc/free.
#ifndef SEAMLESS_RUNTIME_ALLOC_H
#define SEAMLESS_RUNTIME_ALLOC_H

#include "seamless/seamless.h"

#include <cstdlib>

namespace seam_runtime {

struct Allocator {
    void* (*alloc_fn)(void*, size_t);
    void (*free_fn)(void*, void*);
    void* user;

    static Allocator from(const seam_allocator* a) {
        if (a && a->alloc && a->free) return Allocator{a->alloc, a->free, a->user};
        return Allocator{nullptr, nullptr, nullptr};
    }
    void* allocate(size_t size) const { return alloc_fn ? alloc_fn(user, size) : malloc(size); }
    void release(void* p) const {
        if (!p) return;
        if (free_fn) free_fn(user, p);
        else free(p);
    }
};

}  // namespace seam_runtime

#endif
