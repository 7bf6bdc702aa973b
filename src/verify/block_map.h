#pragma once
// The lattice blocks of a cut state by key, in pages of 4³ neighbouring blocks shared between
// states (docs/method.md §35.4): copying a map copies its page table, and a write copies the one
// page it changes, so a state cut from another by a few moves costs what those moves change,
// not what the earlier layers left.

#include <array>
#include <cstdint>
#include <memory>
#include <unordered_map>

namespace vp {

class BlockMap {
  public:
    using Block = std::array<float, 512>;

    /// The block of that key (21 bits per axis, as the material model packs them), or null.
    const Block* find(std::uint64_t key) const;
    std::shared_ptr<const Block> share(std::uint64_t key) const;
    /// Sets a block (never null); copies its page first when another map shares it.
    void set(std::uint64_t key, std::shared_ptr<const Block> block);

    bool empty() const { return size_ == 0; }
    std::size_t size() const { return size_; }

    /// Calls visit(key, block) for every block.
    template <class Visit>
    void forEach(Visit&& visit) const {
        for (const auto& [pageKey, page] : pages_)
            for (int slot = 0; slot < kPageBlocks; ++slot)
                if (page->blocks[slot]) visit(blockKey(pageKey, slot), page->blocks[slot]);
    }
    /// Calls visit(key, after, before) for every block of this map that `before` does not
    /// share (before null where it has none), skipping whole pages the two share.
    template <class Visit>
    void forEachChangedFrom(const BlockMap& before, Visit&& visit) const {
        for (const auto& [pageKey, page] : pages_) {
            const auto old = before.pages_.find(pageKey);
            const Page* oldPage = old == before.pages_.end() ? nullptr : old->second.get();
            if (oldPage == page.get()) continue;
            for (int slot = 0; slot < kPageBlocks; ++slot) {
                const Block* block = page->blocks[slot].get();
                const Block* was = oldPage ? oldPage->blocks[slot].get() : nullptr;
                if (block && block != was) visit(blockKey(pageKey, slot), block, was);
            }
        }
    }

  private:
    static constexpr int kPageBlocks = 64;
    struct Page {
        std::array<std::shared_ptr<const Block>, kPageBlocks> blocks;
    };
    static std::uint64_t pageKey(std::uint64_t key);
    static int slotOf(std::uint64_t key);
    static std::uint64_t blockKey(std::uint64_t pageKey, int slot);

    std::unordered_map<std::uint64_t, std::shared_ptr<Page>> pages_;
    std::size_t size_ = 0;
};

}  // namespace vp
