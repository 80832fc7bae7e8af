// The studio's fixed layout without a window: the arrangement fills the window, hidden
// panels give their room to the Scene, splitters clamp, and a saved layout round-trips while
// an older or broken one falls back to the default.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include "app/studio/layout.h"

namespace gdch::studio {
namespace {

float Right(const LayoutRect& r) { return r.x + r.w; }
float Bottom(const LayoutRect& r) { return r.y + r.h; }

}  // namespace

TEST_CASE("the default layout fills the window: Scene, side and bottom areas, splitters between") {
  const Layout layout;
  const LayoutRects r = layout.Arrange(1400, 900, 20);
  // side: 30 % of 1400 = 420 px at the right, full height below the menu bar
  CHECK(r.side.w == doctest::Approx(420));
  CHECK(Right(r.side) == doctest::Approx(1400));
  CHECK(r.side.y == 20);
  CHECK(Bottom(r.side) == doctest::Approx(900));
  // the Scene and the bottom share what is left of the width: 1400 - 420 - 6
  CHECK(r.scene.w == doctest::Approx(974));
  CHECK(r.bottom.w == doctest::Approx(974));
  // bottom: 30 % of the 880 px below the menu bar = 264; the Scene 880 - 264 - 6 = 610
  CHECK(r.bottom.h == doctest::Approx(264));
  CHECK(r.scene.h == doctest::Approx(610));
  CHECK(Bottom(r.bottom) == doctest::Approx(900));
  // the splitters sit in the gaps
  CHECK(r.side_splitter.x == doctest::Approx(Right(r.scene)));
  CHECK(Right(r.side_splitter) == doctest::Approx(r.side.x));
  CHECK(r.bottom_splitter.y == doctest::Approx(Bottom(r.scene)));
  CHECK(Bottom(r.bottom_splitter) == doctest::Approx(r.bottom.y));
  CHECK(layout.VisibleIn(PanelArea::kSide) == std::vector<std::string>{"Inspector", "Game", "Road"});
  CHECK(layout.VisibleIn(PanelArea::kBottom) ==
        std::vector<std::string>{"Tree", "Beliefs", "History", "Utilities", "Sweep", "Population"});
}

TEST_CASE("an area whose panels are all hidden gives its room to the Scene") {
  Layout layout;
  for (const char* p : {"Inspector", "Game", "Road"}) layout.SetVisible(p, false);
  const LayoutRects r = layout.Arrange(1400, 900, 20);
  CHECK(r.side.w == 0);
  CHECK(r.side_splitter.w == 0);
  CHECK(r.scene.w == doctest::Approx(1400));
  layout.Show("Game");  // one panel back: the area returns, its tab selected
  CHECK(layout.Arrange(1400, 900, 20).side.w == doctest::Approx(420));
  CHECK(layout.TakeSelectRequest(PanelArea::kSide) == "Game");
  CHECK(layout.TakeSelectRequest(PanelArea::kSide).empty());  // read once
}

TEST_CASE("splitters move their boundary and stop at 12 % and 70 %") {
  Layout layout;
  layout.DragSideSplitter(-140, 1400);  // left by 140 px: the side grows by 10 %
  CHECK(layout.side_fraction == doctest::Approx(0.40f));
  layout.DragSideSplitter(-5000, 1400);
  CHECK(layout.side_fraction == doctest::Approx(0.70f));
  layout.DragBottomSplitter(5000, 880);  // far down: the bottom area at its smallest
  CHECK(layout.bottom_fraction == doctest::Approx(0.12f));
}

TEST_CASE("a saved layout round-trips, an older, broken or foreign one gives the default") {
  Layout layout;
  layout.side_fraction = 0.25f;
  layout.bottom_fraction = 0.4f;
  layout.SetVisible("Beliefs", false);
  layout.selected[0] = "Game";
  layout.selected[1] = "Sweep";
  layout.ui_scale = 1.25f;
  const Layout back = Layout::Parse(layout.Serialize());
  CHECK(back.ui_scale == doctest::Approx(1.25f));
  CHECK(Layout::Parse("gdch-studio layout 1\n").ui_scale == 0.0f);  // unset: the monitor's scale
  CHECK(back.side_fraction == doctest::Approx(0.25f));
  CHECK(back.bottom_fraction == doctest::Approx(0.4f));
  CHECK_FALSE(back.visible("Beliefs"));
  CHECK(back.visible("Tree"));
  CHECK(back.selected[0] == "Game");
  CHECK(back.selected[1] == "Sweep");
  CHECK(back.Serialize() == layout.Serialize());

  const std::string defaults = Layout().Serialize();
  for (const std::string& text : {std::string(""),                                  // no file
                                  std::string("gdch-studio layout 0\nhidden=Tree\n"),  // older
                                  std::string("[Window][Scene]\nPos=0,0\n"),          // ImGui's ini
                                  std::string("gdch-studio layout 1\nhidden=Nowhere\n"),
                                  std::string("gdch-studio layout 1\nside_fraction=2\n"),
                                  std::string("gdch-studio layout 1\nside_fraction=abc\n"),
                                  std::string("gdch-studio layout 1\nno equals sign\n"),
                                  std::string("gdch-studio layout 1\nui_scale=9\n")}) {
    CAPTURE(text);
    CHECK(Layout::Parse(text).Serialize() == defaults);
  }
}

}  // namespace gdch::studio

namespace gdch::studio {

TEST_CASE("the areas' panels and their order round-trip, a panel moves to the other area") {
  Layout layout;
  layout.MoveToOtherArea("Beliefs");
  CHECK(layout.AreaOf("Beliefs") == PanelArea::kSide);
  CHECK(layout.VisibleIn(PanelArea::kSide) == std::vector<std::string>{"Inspector", "Game", "Road", "Beliefs"});
  CHECK(layout.VisibleIn(PanelArea::kBottom) == std::vector<std::string>{"Tree", "History", "Utilities", "Sweep", "Population"});
  CHECK(layout.TakeSelectRequest(PanelArea::kSide) == "Beliefs");  // moved to the front of its new area
  layout.SetVisible("Road", false);
  layout.MoveToOtherArea("Road");  // a hidden panel moved shows
  CHECK(layout.visible("Road"));
  CHECK(layout.VisibleIn(PanelArea::kBottom).back() == "Road");
  const Layout back = Layout::Parse(layout.Serialize());
  CHECK(back.VisibleIn(PanelArea::kSide) == layout.VisibleIn(PanelArea::kSide));
  CHECK(back.VisibleIn(PanelArea::kBottom) == layout.VisibleIn(PanelArea::kBottom));
  CHECK(back.Serialize() == layout.Serialize());
  // area lists that name a panel twice or one unknown, or only one of the two: the fallback
  const std::string head = "gdch-studio layout 1\n";
  for (const std::string& lists :
       {std::string("side=Inspector,Game,Road,Tree\nbottom=Tree,Beliefs,History,Utilities,Sweep\n"),  // Tree twice
        std::string("side=Inspector,Game,Road,Map\nbottom=Tree,Beliefs,History,Utilities,Sweep\n"),   // unknown
        std::string("side=Inspector,Game,Road\n"),                                                   // bottom missing
        std::string("side=Inspector,Game,Road\nside=Inspector\nbottom=Tree\n")}) {
    CAPTURE(lists);
    Layout out;
    CHECK_FALSE(Layout::TryParse(head + lists, Layout(), &out));
    CHECK(Layout::Parse(head + lists, layout).Serialize() == layout.Serialize());
  }
  // a panel the lists leave out (saved before it existed) joins the end of its own area
  Layout older;
  REQUIRE(Layout::TryParse(head + "side=Inspector,Game\nbottom=Tree,Beliefs,History,Utilities,Sweep\n", Layout(), &older));
  CHECK(older.VisibleIn(PanelArea::kSide) == std::vector<std::string>{"Inspector", "Game", "Road"});
  CHECK(older.VisibleIn(PanelArea::kBottom).back() == "Population");
  // what a text leaves out is the fallback's: here the arrangement, not the visibility
  const Layout partial = Layout::Parse(head + "side_fraction=0.5\n", layout);
  CHECK(partial.VisibleIn(PanelArea::kSide) == layout.VisibleIn(PanelArea::kSide));
  CHECK(partial.side_fraction == doctest::Approx(0.5f));
}

TEST_CASE("the shipped default layout (assets/layout-default.txt) is the built-in default") {
  std::ifstream in(std::string(GDCH_SOURCE_DIR) + "/assets/layout-default.txt");
  REQUIRE(in);
  std::ostringstream text;
  text << in.rdbuf();
  Layout shipped;
  REQUIRE(Layout::TryParse(text.str(), Layout(), &shipped));
  CHECK(shipped.Serialize() == Layout().Serialize());
}

}  // namespace gdch::studio
