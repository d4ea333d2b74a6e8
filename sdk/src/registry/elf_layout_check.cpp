#include "elf_layout_check.hpp"

#include <elf.h>
#include <link.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace hierarch {
namespace {

using Header = ElfW(Ehdr);
using ProgramHeader = ElfW(Phdr);

#if defined(__LP64__)
constexpr unsigned char kHostClass = ELFCLASS64;
#else
constexpr unsigned char kHostClass = ELFCLASS32;
#endif

#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
constexpr unsigned char kHostData = ELFDATA2LSB;
#else
constexpr unsigned char kHostData = ELFDATA2MSB;
#endif

/// offset + count * size <= file_size, without overflow.
bool withinFile(std::uint64_t offset, std::uint64_t count, std::uint64_t size, std::uint64_t file_size) {
  if (offset > file_size) return false;
  if (size != 0 && count > (file_size - offset) / size) return false;
  return true;
}

std::string bytes(std::uint64_t n) { return std::to_string(n) + " bytes"; }

}  // namespace

std::string elfLayoutProblem(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return "";  // missing or not a regular file: dlopen says so
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  unsigned char ident[EI_NIDENT] = {};
  in.read(reinterpret_cast<char*>(ident), EI_NIDENT);
  if (in.gcount() < SELFMAG || std::memcmp(ident, ELFMAG, SELFMAG) != 0) return "";  // not ELF: dlopen's message
  if (size < sizeof(Header)) return "truncated: " + bytes(size) + ", shorter than an ELF header";
  if (ident[EI_CLASS] != kHostClass) return "an ELF file of another word size than this machine's";
  if (ident[EI_DATA] != kHostData) return "an ELF file of another byte order than this machine's";

  Header header{};
  in.seekg(0);
  in.read(reinterpret_cast<char*>(&header), sizeof header);
  if (!in) return "cannot read the ELF header";
  if (header.e_type != ET_DYN) return "not a shared library (ELF type " + std::to_string(header.e_type) + ")";
  if (header.e_phnum == 0) return "no program headers";
  if (header.e_phentsize != sizeof(ProgramHeader))
    return "program header entries of " + bytes(header.e_phentsize) + ", expected " + bytes(sizeof(ProgramHeader));
  if (!withinFile(header.e_phoff, header.e_phnum, header.e_phentsize, size))
    return "truncated: the program headers end past the end of the file (" + bytes(size) + ")";
  if (header.e_shnum != 0 && !withinFile(header.e_shoff, header.e_shnum, header.e_shentsize, size))
    return "truncated: the section headers end past the end of the file (" + bytes(size) + ")";

  in.seekg(static_cast<std::streamoff>(header.e_phoff));
  for (int i = 0; i < header.e_phnum; ++i) {
    ProgramHeader ph{};
    in.read(reinterpret_cast<char*>(&ph), sizeof ph);
    if (!in) return "cannot read program header " + std::to_string(i);
    if (!withinFile(ph.p_offset, 1, ph.p_filesz, size))
      return "truncated: segment " + std::to_string(i) + " spans bytes " + std::to_string(ph.p_offset) + " to " +
             std::to_string(static_cast<std::uint64_t>(ph.p_offset) + ph.p_filesz) + ", the file has " + bytes(size);
  }
  return "";
}

}  // namespace hierarch
