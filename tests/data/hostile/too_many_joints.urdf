<?xml version="1.0"?>
<robot name="snake500">
  <link name="l0"/>
  <link name="l1"/>
  <link name="l2"/>
  <link name="l3"/>
  <link name="l4"/>
  <link name="l5"/>
  <link name="l6"/>
  <link name="l7"/>
  <link name="l8"/>
  <link name="l9"/>
  <link name="l10"/>
  <link name="l11"/>
  <link name="l12"/>
  <link name="l13"/>
  <link name="l14"/>
  <link name="l15"/>
  <link name="l16"/>
  <link name="l17"/>
  <link name="l18"/>
  <link name="l19"/>
  <link name="l20"/>
  <link name="l21"/>
  <link name="l22"/>
  <link name="l23"/>
  <link name="l24"/>
  <link name="l25"/>
  <link name="l26"/>
  <link name="l27"/>
  <link name="l28"/>
  <link name="l29"/>
  <link name="l30"/>
  <link name="l31"/>
  <link name="l32"/>
  <link name="l33"/>
  <link name="l34"/>
  <link name="l35"/>
  <link name="l36"/>
  <link name="l37"/>
  <link name="l38"/>
  <link name="l39"/>
  <link name="l40"/>
  <link name="l41"/>
  <link name="l42"/>
  <link name="l43"/>
  <link name="l44"/>
  <link name="l45"/>
  <link name="l46"/>
  <link name="l47"/>
  <link name="l48"/>
  <link name="l49"/>
  <link name="l50"/>
  <link name="l51"/>
  <link name="l52"/>
  <link name="l53"/>
  <link name="l54"/>
  <link name="l55"/>
  <link name="l56"/>
  <link name="l57"/>
  <link name="l58"/>
  <link name="l59"/>
  <link name="l60"/>
  <link name="l61"/>
  <link name="l62"/>
  <link name="l63"/>
  <link name="l64"/>
  <link name="l65"/>
  <link name="l66"/>
  <link name="l67"/>
  <link name="l68"/>
  <link name="l69"/>
  <link name="l70"/>
  <link name="l71"/>
  <link name="l72"/>
  <link name="l73"/>
  <link name="l74"/>
  <link name="l75"/>
  <link name="l76"/>
  <link name="l77"/>
  <link name="l78"/>
  <link name="l79"/>
  <link name="l80"/>
  <link name="l81"/>
  <link name="l82"/>
  <link name="l83"/>
  <link name="l84"/>
  <link name="l85"/>
  <link name="l86"/>
  <link name="l87"/>
  <link name="l88"/>
  <link name="l89"/>
  <link name="l90"/>
  <link name="l91"/>
  <link name="l92"/>
  <link name="l93"/>
  <link name="l94"/>
  <link name="l95"/>
  <link name="l96"/>
  <link name="l97"/>
  <link name="l98"/>
  <link name="l99"/>
  <link name="l100"/>
  <link name="l101"/>
  <link name="l102"/>
  <link name="l103"/>
  <link name="l104"/>
  <link name="l105"/>
  <link name="l106"/>
  <link name="l107"/>
  <link name="l108"/>
  <link name="l109"/>
  <link name="l110"/>
  <link name="l111"/>
  <link name="l112"/>
  <link name="l113"/>
  <link name="l114"/>
  <link name="l115"/>
  <link name="l116"/>
  <link name="l117"/>
  <link name="l118"/>
  <link name="l119"/>
  <link name="l120"/>
  <link name="l121"/>
  <link name="l122"/>
  <link name="l123"/>
  <link name="l124"/>
  <link name="l125"/>
  <link name="l126"/>
  <link name="l127"/>
  <link name="l128"/>
  <link name="l129"/>
  <link name="l130"/>
  <link name="l131"/>
  <link name="l132"/>
  <link name="l133"/>
  <link name="l134"/>
  <link name="l135"/>
  <link name="l136"/>
  <link name="l137"/>
  <link name="l138"/>
  <link name="l139"/>
  <link name="l140"/>
  <link name="l141"/>
  <link name="l142"/>
  <link name="l143"/>
  <link name="l144"/>
  <link name="l145"/>
  <link name="l146"/>
  <link name="l147"/>
  <link name="l148"/>
  <link name="l149"/>
  <link name="l150"/>
  <link name="l151"/>
  <link name="l152"/>
  <link name="l153"/>
  <link name="l154"/>
  <link name="l155"/>
  <link name="l156"/>
  <link name="l157"/>
  <link name="l158"/>
  <link name="l159"/>
  <link name="l160"/>
  <link name="l161"/>
  <link name="l162"/>
  <link name="l163"/>
  <link name="l164"/>
  <link name="l165"/>
  <link name="l166"/>
  <link name="l167"/>
  <link name="l168"/>
  <link name="l169"/>
  <link name="l170"/>
  <link name="l171"/>
  <link name="l172"/>
  <link name="l173"/>
  <link name="l174"/>
  <link name="l175"/>
  <link name="l176"/>
  <link name="l177"/>
  <link name="l178"/>
  <link name="l179"/>
  <link name="l180"/>
  <link name="l181"/>
  <link name="l182"/>
  <link name="l183"/>
  <link name="l184"/>
  <link name="l185"/>
  <link name="l186"/>
  <link name="l187"/>
  <link name="l188"/>
  <link name="l189"/>
  <link name="l190"/>
  <link name="l191"/>
  <link name="l192"/>
  <link name="l193"/>
  <link name="l194"/>
  <link name="l195"/>
  <link name="l196"/>
  <link name="l197"/>
  <link name="l198"/>
  <link name="l199"/>
  <link name="l200"/>
  <link name="l201"/>
  <link name="l202"/>
  <link name="l203"/>
  <link name="l204"/>
  <link name="l205"/>
  <link name="l206"/>
  <link name="l207"/>
  <link name="l208"/>
  <link name="l209"/>
  <link name="l210"/>
  <link name="l211"/>
  <link name="l212"/>
  <link name="l213"/>
  <link name="l214"/>
  <link name="l215"/>
  <link name="l216"/>
  <link name="l217"/>
  <link name="l218"/>
  <link name="l219"/>
  <link name="l220"/>
  <link name="l221"/>
  <link name="l222"/>
  <link name="l223"/>
  <link name="l224"/>
  <link name="l225"/>
  <link name="l226"/>
  <link name="l227"/>
  <link name="l228"/>
  <link name="l229"/>
  <link name="l230"/>
  <link name="l231"/>
  <link name="l232"/>
  <link name="l233"/>
  <link name="l234"/>
  <link name="l235"/>
  <link name="l236"/>
  <link name="l237"/>
  <link name="l238"/>
  <link name="l239"/>
  <link name="l240"/>
  <link name="l241"/>
  <link name="l242"/>
  <link name="l243"/>
  <link name="l244"/>
  <link name="l245"/>
  <link name="l246"/>
  <link name="l247"/>
  <link name="l248"/>
  <link name="l249"/>
  <link name="l250"/>
  <link name="l251"/>
  <link name="l252"/>
  <link name="l253"/>
  <link name="l254"/>
  <link name="l255"/>
  <link name="l256"/>
  <link name="l257"/>
  <link name="l258"/>
  <link name="l259"/>
  <link name="l260"/>
  <link name="l261"/>
  <link name="l262"/>
  <link name="l263"/>
  <link name="l264"/>
  <link name="l265"/>
  <link name="l266"/>
  <link name="l267"/>
  <link name="l268"/>
  <link name="l269"/>
  <link name="l270"/>
  <link name="l271"/>
  <link name="l272"/>
  <link name="l273"/>
  <link name="l274"/>
  <link name="l275"/>
  <link name="l276"/>
  <link name="l277"/>
  <link name="l278"/>
  <link name="l279"/>
  <link name="l280"/>
  <link name="l281"/>
  <link name="l282"/>
  <link name="l283"/>
  <link name="l284"/>
  <link name="l285"/>
  <link name="l286"/>
  <link name="l287"/>
  <link name="l288"/>
  <link name="l289"/>
  <link name="l290"/>
  <link name="l291"/>
  <link name="l292"/>
  <link name="l293"/>
  <link name="l294"/>
  <link name="l295"/>
  <link name="l296"/>
  <link name="l297"/>
  <link name="l298"/>
  <link name="l299"/>
  <link name="l300"/>
  <link name="l301"/>
  <link name="l302"/>
  <link name="l303"/>
  <link name="l304"/>
  <link name="l305"/>
  <link name="l306"/>
  <link name="l307"/>
  <link name="l308"/>
  <link name="l309"/>
  <link name="l310"/>
  <link name="l311"/>
  <link name="l312"/>
  <link name="l313"/>
  <link name="l314"/>
  <link name="l315"/>
  <link name="l316"/>
  <link name="l317"/>
  <link name="l318"/>
  <link name="l319"/>
  <link name="l320"/>
  <link name="l321"/>
  <link name="l322"/>
  <link name="l323"/>
  <link name="l324"/>
  <link name="l325"/>
  <link name="l326"/>
  <link name="l327"/>
  <link name="l328"/>
  <link name="l329"/>
  <link name="l330"/>
  <link name="l331"/>
  <link name="l332"/>
  <link name="l333"/>
  <link name="l334"/>
  <link name="l335"/>
  <link name="l336"/>
  <link name="l337"/>
  <link name="l338"/>
  <link name="l339"/>
  <link name="l340"/>
  <link name="l341"/>
  <link name="l342"/>
  <link name="l343"/>
  <link name="l344"/>
  <link name="l345"/>
  <link name="l346"/>
  <link name="l347"/>
  <link name="l348"/>
  <link name="l349"/>
  <link name="l350"/>
  <link name="l351"/>
  <link name="l352"/>
  <link name="l353"/>
  <link name="l354"/>
  <link name="l355"/>
  <link name="l356"/>
  <link name="l357"/>
  <link name="l358"/>
  <link name="l359"/>
  <link name="l360"/>
  <link name="l361"/>
  <link name="l362"/>
  <link name="l363"/>
  <link name="l364"/>
  <link name="l365"/>
  <link name="l366"/>
  <link name="l367"/>
  <link name="l368"/>
  <link name="l369"/>
  <link name="l370"/>
  <link name="l371"/>
  <link name="l372"/>
  <link name="l373"/>
  <link name="l374"/>
  <link name="l375"/>
  <link name="l376"/>
  <link name="l377"/>
  <link name="l378"/>
  <link name="l379"/>
  <link name="l380"/>
  <link name="l381"/>
  <link name="l382"/>
  <link name="l383"/>
  <link name="l384"/>
  <link name="l385"/>
  <link name="l386"/>
  <link name="l387"/>
  <link name="l388"/>
  <link name="l389"/>
  <link name="l390"/>
  <link name="l391"/>
  <link name="l392"/>
  <link name="l393"/>
  <link name="l394"/>
  <link name="l395"/>
  <link name="l396"/>
  <link name="l397"/>
  <link name="l398"/>
  <link name="l399"/>
  <link name="l400"/>
  <link name="l401"/>
  <link name="l402"/>
  <link name="l403"/>
  <link name="l404"/>
  <link name="l405"/>
  <link name="l406"/>
  <link name="l407"/>
  <link name="l408"/>
  <link name="l409"/>
  <link name="l410"/>
  <link name="l411"/>
  <link name="l412"/>
  <link name="l413"/>
  <link name="l414"/>
  <link name="l415"/>
  <link name="l416"/>
  <link name="l417"/>
  <link name="l418"/>
  <link name="l419"/>
  <link name="l420"/>
  <link name="l421"/>
  <link name="l422"/>
  <link name="l423"/>
  <link name="l424"/>
  <link name="l425"/>
  <link name="l426"/>
  <link name="l427"/>
  <link name="l428"/>
  <link name="l429"/>
  <link name="l430"/>
  <link name="l431"/>
  <link name="l432"/>
  <link name="l433"/>
  <link name="l434"/>
  <link name="l435"/>
  <link name="l436"/>
  <link name="l437"/>
  <link name="l438"/>
  <link name="l439"/>
  <link name="l440"/>
  <link name="l441"/>
  <link name="l442"/>
  <link name="l443"/>
  <link name="l444"/>
  <link name="l445"/>
  <link name="l446"/>
  <link name="l447"/>
  <link name="l448"/>
  <link name="l449"/>
  <link name="l450"/>
  <link name="l451"/>
  <link name="l452"/>
  <link name="l453"/>
  <link name="l454"/>
  <link name="l455"/>
  <link name="l456"/>
  <link name="l457"/>
  <link name="l458"/>
  <link name="l459"/>
  <link name="l460"/>
  <link name="l461"/>
  <link name="l462"/>
  <link name="l463"/>
  <link name="l464"/>
  <link name="l465"/>
  <link name="l466"/>
  <link name="l467"/>
  <link name="l468"/>
  <link name="l469"/>
  <link name="l470"/>
  <link name="l471"/>
  <link name="l472"/>
  <link name="l473"/>
  <link name="l474"/>
  <link name="l475"/>
  <link name="l476"/>
  <link name="l477"/>
  <link name="l478"/>
  <link name="l479"/>
  <link name="l480"/>
  <link name="l481"/>
  <link name="l482"/>
  <link name="l483"/>
  <link name="l484"/>
  <link name="l485"/>
  <link name="l486"/>
  <link name="l487"/>
  <link name="l488"/>
  <link name="l489"/>
  <link name="l490"/>
  <link name="l491"/>
  <link name="l492"/>
  <link name="l493"/>
  <link name="l494"/>
  <link name="l495"/>
  <link name="l496"/>
  <link name="l497"/>
  <link name="l498"/>
  <link name="l499"/>
  <link name="l500"/>
  <joint name="j0" type="revolute">
    <parent link="l0"/>
    <child link="l1"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j1" type="revolute">
    <parent link="l1"/>
    <child link="l2"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="l2"/>
    <child link="l3"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j3" type="revolute">
    <parent link="l3"/>
    <child link="l4"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j4" type="revolute">
    <parent link="l4"/>
    <child link="l5"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j5" type="revolute">
    <parent link="l5"/>
    <child link="l6"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j6" type="revolute">
    <parent link="l6"/>
    <child link="l7"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j7" type="revolute">
    <parent link="l7"/>
    <child link="l8"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j8" type="revolute">
    <parent link="l8"/>
    <child link="l9"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j9" type="revolute">
    <parent link="l9"/>
    <child link="l10"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j10" type="revolute">
    <parent link="l10"/>
    <child link="l11"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j11" type="revolute">
    <parent link="l11"/>
    <child link="l12"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j12" type="revolute">
    <parent link="l12"/>
    <child link="l13"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j13" type="revolute">
    <parent link="l13"/>
    <child link="l14"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j14" type="revolute">
    <parent link="l14"/>
    <child link="l15"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j15" type="revolute">
    <parent link="l15"/>
    <child link="l16"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j16" type="revolute">
    <parent link="l16"/>
    <child link="l17"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j17" type="revolute">
    <parent link="l17"/>
    <child link="l18"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j18" type="revolute">
    <parent link="l18"/>
    <child link="l19"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j19" type="revolute">
    <parent link="l19"/>
    <child link="l20"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j20" type="revolute">
    <parent link="l20"/>
    <child link="l21"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j21" type="revolute">
    <parent link="l21"/>
    <child link="l22"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j22" type="revolute">
    <parent link="l22"/>
    <child link="l23"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j23" type="revolute">
    <parent link="l23"/>
    <child link="l24"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j24" type="revolute">
    <parent link="l24"/>
    <child link="l25"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j25" type="revolute">
    <parent link="l25"/>
    <child link="l26"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j26" type="revolute">
    <parent link="l26"/>
    <child link="l27"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j27" type="revolute">
    <parent link="l27"/>
    <child link="l28"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j28" type="revolute">
    <parent link="l28"/>
    <child link="l29"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j29" type="revolute">
    <parent link="l29"/>
    <child link="l30"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j30" type="revolute">
    <parent link="l30"/>
    <child link="l31"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j31" type="revolute">
    <parent link="l31"/>
    <child link="l32"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j32" type="revolute">
    <parent link="l32"/>
    <child link="l33"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j33" type="revolute">
    <parent link="l33"/>
    <child link="l34"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j34" type="revolute">
    <parent link="l34"/>
    <child link="l35"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j35" type="revolute">
    <parent link="l35"/>
    <child link="l36"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j36" type="revolute">
    <parent link="l36"/>
    <child link="l37"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j37" type="revolute">
    <parent link="l37"/>
    <child link="l38"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j38" type="revolute">
    <parent link="l38"/>
    <child link="l39"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j39" type="revolute">
    <parent link="l39"/>
    <child link="l40"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j40" type="revolute">
    <parent link="l40"/>
    <child link="l41"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j41" type="revolute">
    <parent link="l41"/>
    <child link="l42"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j42" type="revolute">
    <parent link="l42"/>
    <child link="l43"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j43" type="revolute">
    <parent link="l43"/>
    <child link="l44"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j44" type="revolute">
    <parent link="l44"/>
    <child link="l45"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j45" type="revolute">
    <parent link="l45"/>
    <child link="l46"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j46" type="revolute">
    <parent link="l46"/>
    <child link="l47"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j47" type="revolute">
    <parent link="l47"/>
    <child link="l48"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j48" type="revolute">
    <parent link="l48"/>
    <child link="l49"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j49" type="revolute">
    <parent link="l49"/>
    <child link="l50"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j50" type="revolute">
    <parent link="l50"/>
    <child link="l51"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j51" type="revolute">
    <parent link="l51"/>
    <child link="l52"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j52" type="revolute">
    <parent link="l52"/>
    <child link="l53"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j53" type="revolute">
    <parent link="l53"/>
    <child link="l54"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j54" type="revolute">
    <parent link="l54"/>
    <child link="l55"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j55" type="revolute">
    <parent link="l55"/>
    <child link="l56"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j56" type="revolute">
    <parent link="l56"/>
    <child link="l57"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j57" type="revolute">
    <parent link="l57"/>
    <child link="l58"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j58" type="revolute">
    <parent link="l58"/>
    <child link="l59"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j59" type="revolute">
    <parent link="l59"/>
    <child link="l60"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j60" type="revolute">
    <parent link="l60"/>
    <child link="l61"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j61" type="revolute">
    <parent link="l61"/>
    <child link="l62"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j62" type="revolute">
    <parent link="l62"/>
    <child link="l63"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j63" type="revolute">
    <parent link="l63"/>
    <child link="l64"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j64" type="revolute">
    <parent link="l64"/>
    <child link="l65"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j65" type="revolute">
    <parent link="l65"/>
    <child link="l66"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j66" type="revolute">
    <parent link="l66"/>
    <child link="l67"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j67" type="revolute">
    <parent link="l67"/>
    <child link="l68"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j68" type="revolute">
    <parent link="l68"/>
    <child link="l69"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j69" type="revolute">
    <parent link="l69"/>
    <child link="l70"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j70" type="revolute">
    <parent link="l70"/>
    <child link="l71"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j71" type="revolute">
    <parent link="l71"/>
    <child link="l72"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j72" type="revolute">
    <parent link="l72"/>
    <child link="l73"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j73" type="revolute">
    <parent link="l73"/>
    <child link="l74"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j74" type="revolute">
    <parent link="l74"/>
    <child link="l75"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j75" type="revolute">
    <parent link="l75"/>
    <child link="l76"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j76" type="revolute">
    <parent link="l76"/>
    <child link="l77"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j77" type="revolute">
    <parent link="l77"/>
    <child link="l78"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j78" type="revolute">
    <parent link="l78"/>
    <child link="l79"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j79" type="revolute">
    <parent link="l79"/>
    <child link="l80"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j80" type="revolute">
    <parent link="l80"/>
    <child link="l81"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j81" type="revolute">
    <parent link="l81"/>
    <child link="l82"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j82" type="revolute">
    <parent link="l82"/>
    <child link="l83"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j83" type="revolute">
    <parent link="l83"/>
    <child link="l84"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j84" type="revolute">
    <parent link="l84"/>
    <child link="l85"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j85" type="revolute">
    <parent link="l85"/>
    <child link="l86"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j86" type="revolute">
    <parent link="l86"/>
    <child link="l87"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j87" type="revolute">
    <parent link="l87"/>
    <child link="l88"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j88" type="revolute">
    <parent link="l88"/>
    <child link="l89"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j89" type="revolute">
    <parent link="l89"/>
    <child link="l90"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j90" type="revolute">
    <parent link="l90"/>
    <child link="l91"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j91" type="revolute">
    <parent link="l91"/>
    <child link="l92"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j92" type="revolute">
    <parent link="l92"/>
    <child link="l93"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j93" type="revolute">
    <parent link="l93"/>
    <child link="l94"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j94" type="revolute">
    <parent link="l94"/>
    <child link="l95"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j95" type="revolute">
    <parent link="l95"/>
    <child link="l96"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j96" type="revolute">
    <parent link="l96"/>
    <child link="l97"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j97" type="revolute">
    <parent link="l97"/>
    <child link="l98"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j98" type="revolute">
    <parent link="l98"/>
    <child link="l99"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j99" type="revolute">
    <parent link="l99"/>
    <child link="l100"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j100" type="revolute">
    <parent link="l100"/>
    <child link="l101"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j101" type="revolute">
    <parent link="l101"/>
    <child link="l102"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j102" type="revolute">
    <parent link="l102"/>
    <child link="l103"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j103" type="revolute">
    <parent link="l103"/>
    <child link="l104"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j104" type="revolute">
    <parent link="l104"/>
    <child link="l105"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j105" type="revolute">
    <parent link="l105"/>
    <child link="l106"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j106" type="revolute">
    <parent link="l106"/>
    <child link="l107"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j107" type="revolute">
    <parent link="l107"/>
    <child link="l108"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j108" type="revolute">
    <parent link="l108"/>
    <child link="l109"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j109" type="revolute">
    <parent link="l109"/>
    <child link="l110"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j110" type="revolute">
    <parent link="l110"/>
    <child link="l111"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j111" type="revolute">
    <parent link="l111"/>
    <child link="l112"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j112" type="revolute">
    <parent link="l112"/>
    <child link="l113"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j113" type="revolute">
    <parent link="l113"/>
    <child link="l114"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j114" type="revolute">
    <parent link="l114"/>
    <child link="l115"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j115" type="revolute">
    <parent link="l115"/>
    <child link="l116"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j116" type="revolute">
    <parent link="l116"/>
    <child link="l117"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j117" type="revolute">
    <parent link="l117"/>
    <child link="l118"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j118" type="revolute">
    <parent link="l118"/>
    <child link="l119"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j119" type="revolute">
    <parent link="l119"/>
    <child link="l120"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j120" type="revolute">
    <parent link="l120"/>
    <child link="l121"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j121" type="revolute">
    <parent link="l121"/>
    <child link="l122"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j122" type="revolute">
    <parent link="l122"/>
    <child link="l123"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j123" type="revolute">
    <parent link="l123"/>
    <child link="l124"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j124" type="revolute">
    <parent link="l124"/>
    <child link="l125"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j125" type="revolute">
    <parent link="l125"/>
    <child link="l126"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j126" type="revolute">
    <parent link="l126"/>
    <child link="l127"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j127" type="revolute">
    <parent link="l127"/>
    <child link="l128"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j128" type="revolute">
    <parent link="l128"/>
    <child link="l129"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j129" type="revolute">
    <parent link="l129"/>
    <child link="l130"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j130" type="revolute">
    <parent link="l130"/>
    <child link="l131"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j131" type="revolute">
    <parent link="l131"/>
    <child link="l132"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j132" type="revolute">
    <parent link="l132"/>
    <child link="l133"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j133" type="revolute">
    <parent link="l133"/>
    <child link="l134"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j134" type="revolute">
    <parent link="l134"/>
    <child link="l135"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j135" type="revolute">
    <parent link="l135"/>
    <child link="l136"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j136" type="revolute">
    <parent link="l136"/>
    <child link="l137"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j137" type="revolute">
    <parent link="l137"/>
    <child link="l138"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j138" type="revolute">
    <parent link="l138"/>
    <child link="l139"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j139" type="revolute">
    <parent link="l139"/>
    <child link="l140"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j140" type="revolute">
    <parent link="l140"/>
    <child link="l141"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j141" type="revolute">
    <parent link="l141"/>
    <child link="l142"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j142" type="revolute">
    <parent link="l142"/>
    <child link="l143"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j143" type="revolute">
    <parent link="l143"/>
    <child link="l144"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j144" type="revolute">
    <parent link="l144"/>
    <child link="l145"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j145" type="revolute">
    <parent link="l145"/>
    <child link="l146"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j146" type="revolute">
    <parent link="l146"/>
    <child link="l147"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j147" type="revolute">
    <parent link="l147"/>
    <child link="l148"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j148" type="revolute">
    <parent link="l148"/>
    <child link="l149"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j149" type="revolute">
    <parent link="l149"/>
    <child link="l150"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j150" type="revolute">
    <parent link="l150"/>
    <child link="l151"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j151" type="revolute">
    <parent link="l151"/>
    <child link="l152"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j152" type="revolute">
    <parent link="l152"/>
    <child link="l153"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j153" type="revolute">
    <parent link="l153"/>
    <child link="l154"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j154" type="revolute">
    <parent link="l154"/>
    <child link="l155"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j155" type="revolute">
    <parent link="l155"/>
    <child link="l156"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j156" type="revolute">
    <parent link="l156"/>
    <child link="l157"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j157" type="revolute">
    <parent link="l157"/>
    <child link="l158"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j158" type="revolute">
    <parent link="l158"/>
    <child link="l159"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j159" type="revolute">
    <parent link="l159"/>
    <child link="l160"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j160" type="revolute">
    <parent link="l160"/>
    <child link="l161"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j161" type="revolute">
    <parent link="l161"/>
    <child link="l162"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j162" type="revolute">
    <parent link="l162"/>
    <child link="l163"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j163" type="revolute">
    <parent link="l163"/>
    <child link="l164"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j164" type="revolute">
    <parent link="l164"/>
    <child link="l165"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j165" type="revolute">
    <parent link="l165"/>
    <child link="l166"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j166" type="revolute">
    <parent link="l166"/>
    <child link="l167"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j167" type="revolute">
    <parent link="l167"/>
    <child link="l168"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j168" type="revolute">
    <parent link="l168"/>
    <child link="l169"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j169" type="revolute">
    <parent link="l169"/>
    <child link="l170"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j170" type="revolute">
    <parent link="l170"/>
    <child link="l171"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j171" type="revolute">
    <parent link="l171"/>
    <child link="l172"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j172" type="revolute">
    <parent link="l172"/>
    <child link="l173"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j173" type="revolute">
    <parent link="l173"/>
    <child link="l174"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j174" type="revolute">
    <parent link="l174"/>
    <child link="l175"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j175" type="revolute">
    <parent link="l175"/>
    <child link="l176"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j176" type="revolute">
    <parent link="l176"/>
    <child link="l177"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j177" type="revolute">
    <parent link="l177"/>
    <child link="l178"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j178" type="revolute">
    <parent link="l178"/>
    <child link="l179"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j179" type="revolute">
    <parent link="l179"/>
    <child link="l180"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j180" type="revolute">
    <parent link="l180"/>
    <child link="l181"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j181" type="revolute">
    <parent link="l181"/>
    <child link="l182"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j182" type="revolute">
    <parent link="l182"/>
    <child link="l183"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j183" type="revolute">
    <parent link="l183"/>
    <child link="l184"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j184" type="revolute">
    <parent link="l184"/>
    <child link="l185"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j185" type="revolute">
    <parent link="l185"/>
    <child link="l186"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j186" type="revolute">
    <parent link="l186"/>
    <child link="l187"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j187" type="revolute">
    <parent link="l187"/>
    <child link="l188"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j188" type="revolute">
    <parent link="l188"/>
    <child link="l189"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j189" type="revolute">
    <parent link="l189"/>
    <child link="l190"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j190" type="revolute">
    <parent link="l190"/>
    <child link="l191"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j191" type="revolute">
    <parent link="l191"/>
    <child link="l192"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j192" type="revolute">
    <parent link="l192"/>
    <child link="l193"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j193" type="revolute">
    <parent link="l193"/>
    <child link="l194"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j194" type="revolute">
    <parent link="l194"/>
    <child link="l195"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j195" type="revolute">
    <parent link="l195"/>
    <child link="l196"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j196" type="revolute">
    <parent link="l196"/>
    <child link="l197"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j197" type="revolute">
    <parent link="l197"/>
    <child link="l198"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j198" type="revolute">
    <parent link="l198"/>
    <child link="l199"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j199" type="revolute">
    <parent link="l199"/>
    <child link="l200"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j200" type="revolute">
    <parent link="l200"/>
    <child link="l201"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j201" type="revolute">
    <parent link="l201"/>
    <child link="l202"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j202" type="revolute">
    <parent link="l202"/>
    <child link="l203"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j203" type="revolute">
    <parent link="l203"/>
    <child link="l204"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j204" type="revolute">
    <parent link="l204"/>
    <child link="l205"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j205" type="revolute">
    <parent link="l205"/>
    <child link="l206"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j206" type="revolute">
    <parent link="l206"/>
    <child link="l207"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j207" type="revolute">
    <parent link="l207"/>
    <child link="l208"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j208" type="revolute">
    <parent link="l208"/>
    <child link="l209"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j209" type="revolute">
    <parent link="l209"/>
    <child link="l210"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j210" type="revolute">
    <parent link="l210"/>
    <child link="l211"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j211" type="revolute">
    <parent link="l211"/>
    <child link="l212"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j212" type="revolute">
    <parent link="l212"/>
    <child link="l213"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j213" type="revolute">
    <parent link="l213"/>
    <child link="l214"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j214" type="revolute">
    <parent link="l214"/>
    <child link="l215"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j215" type="revolute">
    <parent link="l215"/>
    <child link="l216"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j216" type="revolute">
    <parent link="l216"/>
    <child link="l217"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j217" type="revolute">
    <parent link="l217"/>
    <child link="l218"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j218" type="revolute">
    <parent link="l218"/>
    <child link="l219"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j219" type="revolute">
    <parent link="l219"/>
    <child link="l220"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j220" type="revolute">
    <parent link="l220"/>
    <child link="l221"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j221" type="revolute">
    <parent link="l221"/>
    <child link="l222"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j222" type="revolute">
    <parent link="l222"/>
    <child link="l223"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j223" type="revolute">
    <parent link="l223"/>
    <child link="l224"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j224" type="revolute">
    <parent link="l224"/>
    <child link="l225"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j225" type="revolute">
    <parent link="l225"/>
    <child link="l226"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j226" type="revolute">
    <parent link="l226"/>
    <child link="l227"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j227" type="revolute">
    <parent link="l227"/>
    <child link="l228"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j228" type="revolute">
    <parent link="l228"/>
    <child link="l229"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j229" type="revolute">
    <parent link="l229"/>
    <child link="l230"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j230" type="revolute">
    <parent link="l230"/>
    <child link="l231"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j231" type="revolute">
    <parent link="l231"/>
    <child link="l232"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j232" type="revolute">
    <parent link="l232"/>
    <child link="l233"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j233" type="revolute">
    <parent link="l233"/>
    <child link="l234"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j234" type="revolute">
    <parent link="l234"/>
    <child link="l235"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j235" type="revolute">
    <parent link="l235"/>
    <child link="l236"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j236" type="revolute">
    <parent link="l236"/>
    <child link="l237"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j237" type="revolute">
    <parent link="l237"/>
    <child link="l238"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j238" type="revolute">
    <parent link="l238"/>
    <child link="l239"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j239" type="revolute">
    <parent link="l239"/>
    <child link="l240"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j240" type="revolute">
    <parent link="l240"/>
    <child link="l241"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j241" type="revolute">
    <parent link="l241"/>
    <child link="l242"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j242" type="revolute">
    <parent link="l242"/>
    <child link="l243"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j243" type="revolute">
    <parent link="l243"/>
    <child link="l244"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j244" type="revolute">
    <parent link="l244"/>
    <child link="l245"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j245" type="revolute">
    <parent link="l245"/>
    <child link="l246"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j246" type="revolute">
    <parent link="l246"/>
    <child link="l247"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j247" type="revolute">
    <parent link="l247"/>
    <child link="l248"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j248" type="revolute">
    <parent link="l248"/>
    <child link="l249"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j249" type="revolute">
    <parent link="l249"/>
    <child link="l250"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j250" type="revolute">
    <parent link="l250"/>
    <child link="l251"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j251" type="revolute">
    <parent link="l251"/>
    <child link="l252"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j252" type="revolute">
    <parent link="l252"/>
    <child link="l253"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j253" type="revolute">
    <parent link="l253"/>
    <child link="l254"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j254" type="revolute">
    <parent link="l254"/>
    <child link="l255"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j255" type="revolute">
    <parent link="l255"/>
    <child link="l256"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j256" type="revolute">
    <parent link="l256"/>
    <child link="l257"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j257" type="revolute">
    <parent link="l257"/>
    <child link="l258"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j258" type="revolute">
    <parent link="l258"/>
    <child link="l259"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j259" type="revolute">
    <parent link="l259"/>
    <child link="l260"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j260" type="revolute">
    <parent link="l260"/>
    <child link="l261"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j261" type="revolute">
    <parent link="l261"/>
    <child link="l262"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j262" type="revolute">
    <parent link="l262"/>
    <child link="l263"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j263" type="revolute">
    <parent link="l263"/>
    <child link="l264"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j264" type="revolute">
    <parent link="l264"/>
    <child link="l265"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j265" type="revolute">
    <parent link="l265"/>
    <child link="l266"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j266" type="revolute">
    <parent link="l266"/>
    <child link="l267"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j267" type="revolute">
    <parent link="l267"/>
    <child link="l268"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j268" type="revolute">
    <parent link="l268"/>
    <child link="l269"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j269" type="revolute">
    <parent link="l269"/>
    <child link="l270"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j270" type="revolute">
    <parent link="l270"/>
    <child link="l271"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j271" type="revolute">
    <parent link="l271"/>
    <child link="l272"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j272" type="revolute">
    <parent link="l272"/>
    <child link="l273"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j273" type="revolute">
    <parent link="l273"/>
    <child link="l274"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j274" type="revolute">
    <parent link="l274"/>
    <child link="l275"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j275" type="revolute">
    <parent link="l275"/>
    <child link="l276"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j276" type="revolute">
    <parent link="l276"/>
    <child link="l277"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j277" type="revolute">
    <parent link="l277"/>
    <child link="l278"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j278" type="revolute">
    <parent link="l278"/>
    <child link="l279"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j279" type="revolute">
    <parent link="l279"/>
    <child link="l280"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j280" type="revolute">
    <parent link="l280"/>
    <child link="l281"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j281" type="revolute">
    <parent link="l281"/>
    <child link="l282"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j282" type="revolute">
    <parent link="l282"/>
    <child link="l283"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j283" type="revolute">
    <parent link="l283"/>
    <child link="l284"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j284" type="revolute">
    <parent link="l284"/>
    <child link="l285"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j285" type="revolute">
    <parent link="l285"/>
    <child link="l286"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j286" type="revolute">
    <parent link="l286"/>
    <child link="l287"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j287" type="revolute">
    <parent link="l287"/>
    <child link="l288"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j288" type="revolute">
    <parent link="l288"/>
    <child link="l289"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j289" type="revolute">
    <parent link="l289"/>
    <child link="l290"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j290" type="revolute">
    <parent link="l290"/>
    <child link="l291"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j291" type="revolute">
    <parent link="l291"/>
    <child link="l292"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j292" type="revolute">
    <parent link="l292"/>
    <child link="l293"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j293" type="revolute">
    <parent link="l293"/>
    <child link="l294"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j294" type="revolute">
    <parent link="l294"/>
    <child link="l295"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j295" type="revolute">
    <parent link="l295"/>
    <child link="l296"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j296" type="revolute">
    <parent link="l296"/>
    <child link="l297"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j297" type="revolute">
    <parent link="l297"/>
    <child link="l298"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j298" type="revolute">
    <parent link="l298"/>
    <child link="l299"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j299" type="revolute">
    <parent link="l299"/>
    <child link="l300"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j300" type="revolute">
    <parent link="l300"/>
    <child link="l301"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j301" type="revolute">
    <parent link="l301"/>
    <child link="l302"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j302" type="revolute">
    <parent link="l302"/>
    <child link="l303"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j303" type="revolute">
    <parent link="l303"/>
    <child link="l304"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j304" type="revolute">
    <parent link="l304"/>
    <child link="l305"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j305" type="revolute">
    <parent link="l305"/>
    <child link="l306"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j306" type="revolute">
    <parent link="l306"/>
    <child link="l307"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j307" type="revolute">
    <parent link="l307"/>
    <child link="l308"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j308" type="revolute">
    <parent link="l308"/>
    <child link="l309"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j309" type="revolute">
    <parent link="l309"/>
    <child link="l310"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j310" type="revolute">
    <parent link="l310"/>
    <child link="l311"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j311" type="revolute">
    <parent link="l311"/>
    <child link="l312"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j312" type="revolute">
    <parent link="l312"/>
    <child link="l313"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j313" type="revolute">
    <parent link="l313"/>
    <child link="l314"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j314" type="revolute">
    <parent link="l314"/>
    <child link="l315"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j315" type="revolute">
    <parent link="l315"/>
    <child link="l316"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j316" type="revolute">
    <parent link="l316"/>
    <child link="l317"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j317" type="revolute">
    <parent link="l317"/>
    <child link="l318"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j318" type="revolute">
    <parent link="l318"/>
    <child link="l319"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j319" type="revolute">
    <parent link="l319"/>
    <child link="l320"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j320" type="revolute">
    <parent link="l320"/>
    <child link="l321"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j321" type="revolute">
    <parent link="l321"/>
    <child link="l322"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j322" type="revolute">
    <parent link="l322"/>
    <child link="l323"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j323" type="revolute">
    <parent link="l323"/>
    <child link="l324"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j324" type="revolute">
    <parent link="l324"/>
    <child link="l325"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j325" type="revolute">
    <parent link="l325"/>
    <child link="l326"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j326" type="revolute">
    <parent link="l326"/>
    <child link="l327"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j327" type="revolute">
    <parent link="l327"/>
    <child link="l328"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j328" type="revolute">
    <parent link="l328"/>
    <child link="l329"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j329" type="revolute">
    <parent link="l329"/>
    <child link="l330"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j330" type="revolute">
    <parent link="l330"/>
    <child link="l331"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j331" type="revolute">
    <parent link="l331"/>
    <child link="l332"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j332" type="revolute">
    <parent link="l332"/>
    <child link="l333"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j333" type="revolute">
    <parent link="l333"/>
    <child link="l334"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j334" type="revolute">
    <parent link="l334"/>
    <child link="l335"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j335" type="revolute">
    <parent link="l335"/>
    <child link="l336"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j336" type="revolute">
    <parent link="l336"/>
    <child link="l337"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j337" type="revolute">
    <parent link="l337"/>
    <child link="l338"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j338" type="revolute">
    <parent link="l338"/>
    <child link="l339"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j339" type="revolute">
    <parent link="l339"/>
    <child link="l340"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j340" type="revolute">
    <parent link="l340"/>
    <child link="l341"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j341" type="revolute">
    <parent link="l341"/>
    <child link="l342"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j342" type="revolute">
    <parent link="l342"/>
    <child link="l343"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j343" type="revolute">
    <parent link="l343"/>
    <child link="l344"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j344" type="revolute">
    <parent link="l344"/>
    <child link="l345"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j345" type="revolute">
    <parent link="l345"/>
    <child link="l346"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j346" type="revolute">
    <parent link="l346"/>
    <child link="l347"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j347" type="revolute">
    <parent link="l347"/>
    <child link="l348"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j348" type="revolute">
    <parent link="l348"/>
    <child link="l349"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j349" type="revolute">
    <parent link="l349"/>
    <child link="l350"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j350" type="revolute">
    <parent link="l350"/>
    <child link="l351"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j351" type="revolute">
    <parent link="l351"/>
    <child link="l352"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j352" type="revolute">
    <parent link="l352"/>
    <child link="l353"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j353" type="revolute">
    <parent link="l353"/>
    <child link="l354"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j354" type="revolute">
    <parent link="l354"/>
    <child link="l355"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j355" type="revolute">
    <parent link="l355"/>
    <child link="l356"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j356" type="revolute">
    <parent link="l356"/>
    <child link="l357"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j357" type="revolute">
    <parent link="l357"/>
    <child link="l358"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j358" type="revolute">
    <parent link="l358"/>
    <child link="l359"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j359" type="revolute">
    <parent link="l359"/>
    <child link="l360"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j360" type="revolute">
    <parent link="l360"/>
    <child link="l361"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j361" type="revolute">
    <parent link="l361"/>
    <child link="l362"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j362" type="revolute">
    <parent link="l362"/>
    <child link="l363"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j363" type="revolute">
    <parent link="l363"/>
    <child link="l364"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j364" type="revolute">
    <parent link="l364"/>
    <child link="l365"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j365" type="revolute">
    <parent link="l365"/>
    <child link="l366"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j366" type="revolute">
    <parent link="l366"/>
    <child link="l367"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j367" type="revolute">
    <parent link="l367"/>
    <child link="l368"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j368" type="revolute">
    <parent link="l368"/>
    <child link="l369"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j369" type="revolute">
    <parent link="l369"/>
    <child link="l370"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j370" type="revolute">
    <parent link="l370"/>
    <child link="l371"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j371" type="revolute">
    <parent link="l371"/>
    <child link="l372"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j372" type="revolute">
    <parent link="l372"/>
    <child link="l373"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j373" type="revolute">
    <parent link="l373"/>
    <child link="l374"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j374" type="revolute">
    <parent link="l374"/>
    <child link="l375"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j375" type="revolute">
    <parent link="l375"/>
    <child link="l376"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j376" type="revolute">
    <parent link="l376"/>
    <child link="l377"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j377" type="revolute">
    <parent link="l377"/>
    <child link="l378"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j378" type="revolute">
    <parent link="l378"/>
    <child link="l379"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j379" type="revolute">
    <parent link="l379"/>
    <child link="l380"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j380" type="revolute">
    <parent link="l380"/>
    <child link="l381"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j381" type="revolute">
    <parent link="l381"/>
    <child link="l382"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j382" type="revolute">
    <parent link="l382"/>
    <child link="l383"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j383" type="revolute">
    <parent link="l383"/>
    <child link="l384"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j384" type="revolute">
    <parent link="l384"/>
    <child link="l385"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j385" type="revolute">
    <parent link="l385"/>
    <child link="l386"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j386" type="revolute">
    <parent link="l386"/>
    <child link="l387"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j387" type="revolute">
    <parent link="l387"/>
    <child link="l388"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j388" type="revolute">
    <parent link="l388"/>
    <child link="l389"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j389" type="revolute">
    <parent link="l389"/>
    <child link="l390"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j390" type="revolute">
    <parent link="l390"/>
    <child link="l391"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j391" type="revolute">
    <parent link="l391"/>
    <child link="l392"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j392" type="revolute">
    <parent link="l392"/>
    <child link="l393"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j393" type="revolute">
    <parent link="l393"/>
    <child link="l394"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j394" type="revolute">
    <parent link="l394"/>
    <child link="l395"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j395" type="revolute">
    <parent link="l395"/>
    <child link="l396"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j396" type="revolute">
    <parent link="l396"/>
    <child link="l397"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j397" type="revolute">
    <parent link="l397"/>
    <child link="l398"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j398" type="revolute">
    <parent link="l398"/>
    <child link="l399"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j399" type="revolute">
    <parent link="l399"/>
    <child link="l400"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j400" type="revolute">
    <parent link="l400"/>
    <child link="l401"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j401" type="revolute">
    <parent link="l401"/>
    <child link="l402"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j402" type="revolute">
    <parent link="l402"/>
    <child link="l403"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j403" type="revolute">
    <parent link="l403"/>
    <child link="l404"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j404" type="revolute">
    <parent link="l404"/>
    <child link="l405"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j405" type="revolute">
    <parent link="l405"/>
    <child link="l406"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j406" type="revolute">
    <parent link="l406"/>
    <child link="l407"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j407" type="revolute">
    <parent link="l407"/>
    <child link="l408"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j408" type="revolute">
    <parent link="l408"/>
    <child link="l409"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j409" type="revolute">
    <parent link="l409"/>
    <child link="l410"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j410" type="revolute">
    <parent link="l410"/>
    <child link="l411"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j411" type="revolute">
    <parent link="l411"/>
    <child link="l412"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j412" type="revolute">
    <parent link="l412"/>
    <child link="l413"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j413" type="revolute">
    <parent link="l413"/>
    <child link="l414"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j414" type="revolute">
    <parent link="l414"/>
    <child link="l415"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j415" type="revolute">
    <parent link="l415"/>
    <child link="l416"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j416" type="revolute">
    <parent link="l416"/>
    <child link="l417"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j417" type="revolute">
    <parent link="l417"/>
    <child link="l418"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j418" type="revolute">
    <parent link="l418"/>
    <child link="l419"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j419" type="revolute">
    <parent link="l419"/>
    <child link="l420"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j420" type="revolute">
    <parent link="l420"/>
    <child link="l421"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j421" type="revolute">
    <parent link="l421"/>
    <child link="l422"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j422" type="revolute">
    <parent link="l422"/>
    <child link="l423"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j423" type="revolute">
    <parent link="l423"/>
    <child link="l424"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j424" type="revolute">
    <parent link="l424"/>
    <child link="l425"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j425" type="revolute">
    <parent link="l425"/>
    <child link="l426"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j426" type="revolute">
    <parent link="l426"/>
    <child link="l427"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j427" type="revolute">
    <parent link="l427"/>
    <child link="l428"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j428" type="revolute">
    <parent link="l428"/>
    <child link="l429"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j429" type="revolute">
    <parent link="l429"/>
    <child link="l430"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j430" type="revolute">
    <parent link="l430"/>
    <child link="l431"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j431" type="revolute">
    <parent link="l431"/>
    <child link="l432"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j432" type="revolute">
    <parent link="l432"/>
    <child link="l433"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j433" type="revolute">
    <parent link="l433"/>
    <child link="l434"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j434" type="revolute">
    <parent link="l434"/>
    <child link="l435"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j435" type="revolute">
    <parent link="l435"/>
    <child link="l436"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j436" type="revolute">
    <parent link="l436"/>
    <child link="l437"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j437" type="revolute">
    <parent link="l437"/>
    <child link="l438"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j438" type="revolute">
    <parent link="l438"/>
    <child link="l439"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j439" type="revolute">
    <parent link="l439"/>
    <child link="l440"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j440" type="revolute">
    <parent link="l440"/>
    <child link="l441"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j441" type="revolute">
    <parent link="l441"/>
    <child link="l442"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j442" type="revolute">
    <parent link="l442"/>
    <child link="l443"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j443" type="revolute">
    <parent link="l443"/>
    <child link="l444"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j444" type="revolute">
    <parent link="l444"/>
    <child link="l445"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j445" type="revolute">
    <parent link="l445"/>
    <child link="l446"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j446" type="revolute">
    <parent link="l446"/>
    <child link="l447"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j447" type="revolute">
    <parent link="l447"/>
    <child link="l448"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j448" type="revolute">
    <parent link="l448"/>
    <child link="l449"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j449" type="revolute">
    <parent link="l449"/>
    <child link="l450"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j450" type="revolute">
    <parent link="l450"/>
    <child link="l451"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j451" type="revolute">
    <parent link="l451"/>
    <child link="l452"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j452" type="revolute">
    <parent link="l452"/>
    <child link="l453"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j453" type="revolute">
    <parent link="l453"/>
    <child link="l454"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j454" type="revolute">
    <parent link="l454"/>
    <child link="l455"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j455" type="revolute">
    <parent link="l455"/>
    <child link="l456"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j456" type="revolute">
    <parent link="l456"/>
    <child link="l457"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j457" type="revolute">
    <parent link="l457"/>
    <child link="l458"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j458" type="revolute">
    <parent link="l458"/>
    <child link="l459"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j459" type="revolute">
    <parent link="l459"/>
    <child link="l460"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j460" type="revolute">
    <parent link="l460"/>
    <child link="l461"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j461" type="revolute">
    <parent link="l461"/>
    <child link="l462"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j462" type="revolute">
    <parent link="l462"/>
    <child link="l463"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j463" type="revolute">
    <parent link="l463"/>
    <child link="l464"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j464" type="revolute">
    <parent link="l464"/>
    <child link="l465"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j465" type="revolute">
    <parent link="l465"/>
    <child link="l466"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j466" type="revolute">
    <parent link="l466"/>
    <child link="l467"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j467" type="revolute">
    <parent link="l467"/>
    <child link="l468"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j468" type="revolute">
    <parent link="l468"/>
    <child link="l469"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j469" type="revolute">
    <parent link="l469"/>
    <child link="l470"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j470" type="revolute">
    <parent link="l470"/>
    <child link="l471"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j471" type="revolute">
    <parent link="l471"/>
    <child link="l472"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j472" type="revolute">
    <parent link="l472"/>
    <child link="l473"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j473" type="revolute">
    <parent link="l473"/>
    <child link="l474"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j474" type="revolute">
    <parent link="l474"/>
    <child link="l475"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j475" type="revolute">
    <parent link="l475"/>
    <child link="l476"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j476" type="revolute">
    <parent link="l476"/>
    <child link="l477"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j477" type="revolute">
    <parent link="l477"/>
    <child link="l478"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j478" type="revolute">
    <parent link="l478"/>
    <child link="l479"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j479" type="revolute">
    <parent link="l479"/>
    <child link="l480"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j480" type="revolute">
    <parent link="l480"/>
    <child link="l481"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j481" type="revolute">
    <parent link="l481"/>
    <child link="l482"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j482" type="revolute">
    <parent link="l482"/>
    <child link="l483"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j483" type="revolute">
    <parent link="l483"/>
    <child link="l484"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j484" type="revolute">
    <parent link="l484"/>
    <child link="l485"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j485" type="revolute">
    <parent link="l485"/>
    <child link="l486"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j486" type="revolute">
    <parent link="l486"/>
    <child link="l487"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j487" type="revolute">
    <parent link="l487"/>
    <child link="l488"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j488" type="revolute">
    <parent link="l488"/>
    <child link="l489"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j489" type="revolute">
    <parent link="l489"/>
    <child link="l490"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j490" type="revolute">
    <parent link="l490"/>
    <child link="l491"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j491" type="revolute">
    <parent link="l491"/>
    <child link="l492"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j492" type="revolute">
    <parent link="l492"/>
    <child link="l493"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j493" type="revolute">
    <parent link="l493"/>
    <child link="l494"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j494" type="revolute">
    <parent link="l494"/>
    <child link="l495"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j495" type="revolute">
    <parent link="l495"/>
    <child link="l496"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j496" type="revolute">
    <parent link="l496"/>
    <child link="l497"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j497" type="revolute">
    <parent link="l497"/>
    <child link="l498"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j498" type="revolute">
    <parent link="l498"/>
    <child link="l499"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j499" type="revolute">
    <parent link="l499"/>
    <child link="l500"/>
    <origin xyz="0.1 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
  </joint>

</robot>
