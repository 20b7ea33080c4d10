// The six NOCS categories (ids as in the NOCS data sets) and their symmetry, shared by every layer.
#pragma once
#include <array>
#include <optional>
#include <string>

namespace dtf {

enum class Category : int { Distractor = 0, Bottle = 1, Bowl = 2, Camera = 3, Can = 4, Laptop = 5, Mug = 6 };

// The six evaluated categories, in NOCS id order (Distractor is not one of them).
constexpr std::array<Category, 6> kCategories = {Category::Bottle, Category::Bowl, Category::Camera,
                                                 Category::Can,    Category::Laptop, Category::Mug};
constexpr int kNumCategories = 6;

// "bottle", "bowl", ...; "distractor" for id 0.
const std::string& categoryName(Category c);
// Parses a lower-case name; nullopt for anything else.
std::optional<Category> categoryFromName(const std::string& name);
// Parses a NOCS class id 0..6; nullopt for anything else.
std::optional<Category> categoryFromId(int id);
inline int categoryId(Category c) { return static_cast<int>(c); }
// Index 0..5 into kCategories (for per-category arrays and network channels); Distractor -> -1.
inline int categoryIndex(Category c) { return static_cast<int>(c) - 1; }

// Bottle, bowl and can are symmetric about their own y axis; a mug is when its handle is hidden.
bool isAxisSymmetric(Category c, bool handleVisible = true);

}  // namespace dtf
