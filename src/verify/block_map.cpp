#include "block_map.h"

namespace vp {

namespace {

constexpr std::uint64_t kField = (1u << 21) - 1;

std::uint64_t field(std::uint64_t key, int axis) {
    return key >> (21 * axis) & kField;
}

}  // namespace

// A key's fields are the block's indices offset by 2²⁰, so a page is the fields shifted by two
// and a slot their low two bits.
std::uint64_t BlockMap::pageKey(std::uint64_t key) {
    return field(key, 0) >> 2 | (field(key, 1) >> 2) << 21 | (field(key, 2) >> 2) << 42;
}

int BlockMap::slotOf(std::uint64_t key) {
    return static_cast<int>((field(key, 0) & 3) | (field(key, 1) & 3) << 2 |
                            (field(key, 2) & 3) << 4);
}

std::uint64_t BlockMap::blockKey(std::uint64_t page, int slot) {
    const auto axis = [&](int a) {
        return (field(page, a) << 2 | static_cast<std::uint64_t>(slot >> (2 * a) & 3)) << (21 * a);
    };
    return axis(0) | axis(1) | axis(2);
}

const BlockMap::Block* BlockMap::find(std::uint64_t key) const {
    const auto page = pages_.find(pageKey(key));
    return page == pages_.end() ? nullptr : page->second->blocks[slotOf(key)].get();
}

std::shared_ptr<const BlockMap::Block> BlockMap::share(std::uint64_t key) const {
    const auto page = pages_.find(pageKey(key));
    return page == pages_.end() ? nullptr : page->second->blocks[slotOf(key)];
}

void BlockMap::set(std::uint64_t key, std::shared_ptr<const Block> block) {
    std::shared_ptr<Page>& page = pages_[pageKey(key)];
    if (!page)
        page = std::make_shared<Page>();
    else if (page.use_count() > 1)
        page = std::make_shared<Page>(*page);
    std::shared_ptr<const Block>& slot = page->blocks[slotOf(key)];
    size_ += !slot;
    slot = std::move(block);
}

}  // namespace vp
