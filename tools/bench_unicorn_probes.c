/* Probes for tools/bench_cycles.py: what unicorn costs with the pieces of the F446 emulator's
 * hooks, measured beside unicorn alone on the same ELF (the emulator's own code is
 * hilbench/devices/f446/native/f446hooks.c; this is the same flash alias reduced to itself).
 *
 * - probe_block_hook: an empty C block hook, the floor for any per-block cycle accounting.
 * - probe_flash_alias: data reads from flash seen without a memory hook. In the virtual-TLB mode
 *   (UC_TLB_VIRTUAL) a TLB fill hook maps a data load from a flash page to an MMIO alias of it
 *   (a uc_mmio_map region whose callback reads the same bytes), and an instruction fetch to the
 *   flash itself with execute permission only, so a data read never hits a fetch's TLB entry.
 *   The loads and stores elsewhere keep unicorn's fast path (no UC_HOOK_MEM_READ/WRITE exists). */

#include <stdint.h>
#include <string.h>
#include <unicorn/unicorn.h>

#define FLASH_BASE 0x08000000u
#define FLASH_SIZE 0x80000u
#define ALIAS_BASE 0x60000000u   /* unmapped on the bench's unicorn alone */

static uint64_t alias_reads, tlb_fills;
static const uint8_t *flash;

static void on_block(uc_engine *uc, uint64_t address, uint32_t size, void *user)
{
    (void)uc; (void)address; (void)size; (void)user;
}

int probe_block_hook(uc_engine *uc)
{
    uc_hook hook;
    return (int)uc_hook_add(uc, &hook, UC_HOOK_BLOCK, (void *)on_block, NULL, 1, 0);
}

static bool on_tlb_fill(uc_engine *uc, uint64_t address, uc_mem_type type, uc_tlb_entry *entry, void *user)
{
    (void)uc; (void)user;
    tlb_fills++;
    const int in_flash = (address >= FLASH_BASE && address < FLASH_BASE + FLASH_SIZE) || address < FLASH_SIZE;
    entry->paddr = address;
    entry->perms = UC_PROT_ALL;
    if (in_flash && type == UC_MEM_READ) {
        entry->paddr = ALIAS_BASE + (address & (FLASH_SIZE - 1u));
        entry->perms = UC_PROT_READ;
    } else if (in_flash) {
        entry->perms = UC_PROT_EXEC;
    }
    return true;
}

static uint64_t alias_read(uc_engine *uc, uint64_t offset, unsigned size, void *user)
{
    (void)uc; (void)user;
    alias_reads++;
    uint64_t value = 0;
    memcpy(&value, flash + offset, size);
    return value;
}

int probe_flash_alias(uc_engine *uc, const uint8_t *flash_bytes)
{
    uc_hook hook;
    flash = flash_bytes;
    uc_err err = uc_ctl(uc, UC_CTL_WRITE(UC_CTL_TLB_TYPE, 1), UC_TLB_VIRTUAL);
    if (err == UC_ERR_OK) err = uc_hook_add(uc, &hook, UC_HOOK_TLB_FILL, (void *)on_tlb_fill, NULL, 1, 0);
    if (err == UC_ERR_OK) err = uc_mmio_map(uc, ALIAS_BASE, FLASH_SIZE, alias_read, NULL, NULL, NULL);
    return (int)err;
}

uint64_t probe_alias_reads(void) { return alias_reads; }
uint64_t probe_tlb_fills(void) { return tlb_fills; }
