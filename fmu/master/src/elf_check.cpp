#include "elf_check.hpp"

#include <elf.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace aerowrench::cosim {
namespace {

#if defined(__x86_64__)
constexpr Elf64_Half kMachine = EM_X86_64;
#elif defined(__aarch64__)
constexpr Elf64_Half kMachine = EM_AARCH64;
#else
#error "check_shared_library: unknown machine"
#endif

// offset + count * size <= file size, without overflow.
bool fits(std::uint64_t offset, std::uint64_t count, std::uint64_t size, std::uint64_t file_size) {
  if (offset > file_size) return false;
  return size == 0 || count <= (file_size - offset) / size;
}

template <typename T>
std::vector<T> read_table(std::ifstream& in, std::uint64_t offset, std::uint64_t count) {
  std::vector<T> table(count);
  in.seekg(static_cast<std::streamoff>(offset));
  in.read(reinterpret_cast<char*>(table.data()), static_cast<std::streamsize>(count * sizeof(T)));
  if (!in) throw std::runtime_error("cannot read");
  return table;
}

}  // namespace

void check_shared_library(const std::filesystem::path& library) {
  const auto fault = [&](const std::string& what) {
    return std::runtime_error("cannot load " + library.string() + ": " + what);
  };
  std::error_code error;
  const std::uint64_t size = std::filesystem::file_size(library, error);
  std::ifstream in(library, std::ios::binary);
  if (error || !in) throw fault("cannot read it");
  Elf64_Ehdr header{};
  if (!in.read(reinterpret_cast<char*>(&header), sizeof header) ||
      std::memcmp(header.e_ident, ELFMAG, SELFMAG) != 0) {
    throw fault("not an ELF file (" + std::to_string(size) + " bytes)");
  }
  if (header.e_ident[EI_CLASS] != ELFCLASS64 || header.e_ident[EI_DATA] != ELFDATA2LSB ||
      header.e_machine != kMachine) {
    throw fault("an ELF file for another machine");
  }
  if (header.e_type != ET_DYN) throw fault("not a shared object");
  if (header.e_phentsize != sizeof(Elf64_Phdr) || header.e_phnum == 0 ||
      !fits(header.e_phoff, header.e_phnum, sizeof(Elf64_Phdr), size)) {
    throw fault("its program header table lies beyond the end of the file (" +
                std::to_string(size) + " bytes): truncated?");
  }
  for (const Elf64_Phdr& segment : read_table<Elf64_Phdr>(in, header.e_phoff, header.e_phnum)) {
    if (segment.p_type == PT_LOAD && !fits(segment.p_offset, 1, segment.p_filesz, size)) {
      throw fault("a loaded segment ends at byte " +
                  std::to_string(segment.p_offset + segment.p_filesz) +
                  ", beyond the end of the file (" + std::to_string(size) + " bytes): truncated?");
    }
  }
  if (header.e_shoff == 0) return;  // no section table (allowed)
  if (header.e_shentsize != sizeof(Elf64_Shdr) ||
      !fits(header.e_shoff, header.e_shnum, sizeof(Elf64_Shdr), size)) {
    throw fault("its section header table lies beyond the end of the file (" +
                std::to_string(size) + " bytes): truncated?");
  }
  for (const Elf64_Shdr& section : read_table<Elf64_Shdr>(in, header.e_shoff, header.e_shnum)) {
    if (section.sh_type != SHT_NOBITS && !fits(section.sh_offset, 1, section.sh_size, size)) {
      throw fault("a section ends beyond the end of the file (" + std::to_string(size) +
                  " bytes): truncated?");
    }
  }
}

}  // namespace aerowrench::cosim
