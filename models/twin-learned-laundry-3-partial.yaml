# Learned by `clothsep learn` (behaviors/lab/learner.py): the base statistics
# file's counts plus the grasp outcomes and observations that episode and
# calibration logs attest (ground truth), a Dirichlet posterior per table row
# (counts + the base's counts, smoothed with alpha below).  Grasp tables per
# action (so per direction), observation tables per area.  The logs (by
# sha256) and the counts added are in the provenance; samples whose truth
# could not be attributed were set apart, not counted.
format: clothsep-statistics/1
name: twin-laundry-seed13
provenance: |-
  Measured in the twin (clothsep 0.1.0): 1317 trials used, 3 discarded, 20 per cell, seed 13; plus the 440 trials of calibration-laundry-seed12.jsonl (sha256 e77e62e0ccae25e5), world laundry, frames counted by the project's perception; actions and settings from paper.yaml.
  Learned by clothsep learn (clothsep 0.1.0) on twin.yaml (sha256 7c87f3ded1a4ac094045600aa972235bee486c6311cc995359f05064f1e46275) from 100 logs (100 episode, 0 calibration): 2086 grasp samples and 4384 observation samples added, 116 grasp and 20 observation samples set apart.
  - log sha256 48830a24145d327de16da4b82e5308c551afaf9bf669ba8417dfe6c6d501e952 laundry-3-partial-seed4001.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 08bbcdfa2aa306b8ec4f851ab28cf99dc022d92de90ac8b0db0e8f8689dfb28c laundry-3-partial-seed4002.jsonl (episode): grasp +13, observe +28, set apart 1 grasp / 0 observation
  - log sha256 d031755736ca058a76ae26880b0e94e24b73dff2ee59d83f2db08b82d598f1c8 laundry-3-partial-seed4003.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 25f84228a9ea52383e7fa0f12eb21e434a99baec4875e316de79897089d04db9 laundry-3-partial-seed4004.jsonl (episode): grasp +28, observe +58, set apart 1 grasp / 0 observation
  - log sha256 4eebd5ab60d9608c773911aa13eeca37016d42adffcba73f2240625897e6fc7a laundry-3-partial-seed4005.jsonl (episode): grasp +31, observe +56, set apart 3 grasp / 12 observation
  - log sha256 d259dbbc5c39cce1c39c240e7986ec7d25bdd5110dfd917fbca2befcb3a39dee laundry-3-partial-seed4006.jsonl (episode): grasp +8, observe +16, set apart 0 grasp / 0 observation
  - log sha256 c8623b548ae1e6a7387d6f9b7f3967d49d4e0ba6a5043f8b059b02f503506572 laundry-3-partial-seed4007.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 97418fd41deeb81724a6f21690a338606400983a15634ba773fa25f684afb33a laundry-3-partial-seed4008.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 5b1edc7d4d2f146a725361126ae9f2a3c183164c46fb6559fb68d82bb09e37f4 laundry-3-partial-seed4009.jsonl (episode): grasp +6, observe +16, set apart 2 grasp / 0 observation
  - log sha256 b6585b0a6ae8352445c7faf71283eaaefccf19799a1ce7a2fe43b2cf84e9c90e laundry-3-partial-seed4010.jsonl (episode): grasp +18, observe +38, set apart 1 grasp / 0 observation
  - log sha256 f433896224251694ec97296b5b22f8ed959255d0dea5845cf9b6c338b418bae6 laundry-3-partial-seed4011.jsonl (episode): grasp +32, observe +66, set apart 1 grasp / 0 observation
  - log sha256 542b687b1a13e114b92a69b9f7b7d9ea6638b23f42c14ee10f24fb677e6ff960 laundry-3-partial-seed4012.jsonl (episode): grasp +19, observe +40, set apart 1 grasp / 0 observation
  - log sha256 8a7194a9c76288396627cfbd6d444963ef51c351cb73d5fd4a5e0c1970443adc laundry-3-partial-seed4013.jsonl (episode): grasp +20, observe +42, set apart 1 grasp / 0 observation
  - log sha256 0843e5f54b2667c4788348121232000cd8d8ac987ce287877d0c447f18d5c948 laundry-3-partial-seed4014.jsonl (episode): grasp +39, observe +82, set apart 2 grasp / 0 observation
  - log sha256 d8f07202173772527fd945e0570486b762527de6df422aad39f919ef35d783e4 laundry-3-partial-seed4015.jsonl (episode): grasp +18, observe +38, set apart 1 grasp / 0 observation
  - log sha256 e0abd97bf09ef4ec1773edc3d7d4d4c2a57d1a67171ba7a6d9e433afecaed2de laundry-3-partial-seed4016.jsonl (episode): grasp +39, observe +82, set apart 2 grasp / 0 observation
  - log sha256 640c74d3e18e10b516ba5b378473cfdb39e9fc5e0d9ae6adc81ccb33950c66f9 laundry-3-partial-seed4017.jsonl (episode): grasp +18, observe +38, set apart 1 grasp / 0 observation
  - log sha256 5f0d877290e06b73739ca77ff19ab5eecf95c10198bafbeb33feed6c871d400d laundry-3-partial-seed4018.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 4163c4bc75a78a8a4ac46e8f694702b690a3b401c9181838cbe6b1c86f6ab30c laundry-3-partial-seed4019.jsonl (episode): grasp +33, observe +70, set apart 2 grasp / 0 observation
  - log sha256 6d5dbaf15273b4430ac8e6903dfbd7bf97272073b7c2f51150c52ddeba8653c8 laundry-3-partial-seed4020.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 ee88c0d319fa9db88b23c9b7a5118c220da812c43c12e07677a1eac73bc68c9b laundry-3-partial-seed4021.jsonl (episode): grasp +38, observe +80, set apart 3 grasp / 2 observation
  - log sha256 e0e4847e9807ac912166d4d0a7494e3cd0a4c5697f8c12a0852e05531ebf13ba laundry-3-partial-seed4022.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 3c35cc9fe20e2ec717ea31bce9f675347e3ce1daee42ad6ec3325883b6cb1c7c laundry-3-partial-seed4023.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 71950687ce2323415d4ef6ee466c0f5122c19dce4ab86279105a831af89d364f laundry-3-partial-seed4024.jsonl (episode): grasp +36, observe +74, set apart 1 grasp / 0 observation
  - log sha256 aaf97bf24c0de5589bb7af3c9c779f9a2d4d8497b318fc3cdbd215222e045491 laundry-3-partial-seed4025.jsonl (episode): grasp +8, observe +16, set apart 0 grasp / 0 observation
  - log sha256 75ab02c19709ec62a92c1373b96faa02c21b8946be547debec6a61fac940cdb7 laundry-3-partial-seed4026.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 61480488c97c4aaaf9459a63a2a6d754940a8ffefdbb1027b2c113947c673873 laundry-3-partial-seed4027.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 6bcc33a13d4c5a4827e3f7a100f13530466dd83cc1ba6b56cfc9fdd04ee9229b laundry-3-partial-seed4028.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 f9ef1617de2d6142521e44da812593e9202cbc9b3be4a46ddcde40168f7211ce laundry-3-partial-seed4029.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 8ec2b97e4dcfab0adbf01f826bc52f08d468ed19a1f292ebc886d70e248db78c laundry-3-partial-seed4030.jsonl (episode): grasp +39, observe +82, set apart 2 grasp / 0 observation
  - log sha256 8e4d2ebe29af91d49f61ca4531411132a034f78c32307064e2150798698033d4 laundry-3-partial-seed4031.jsonl (episode): grasp +19, observe +40, set apart 1 grasp / 0 observation
  - log sha256 4819ca62836f186e11f873d6bbdff7298388b9aeb9259599a055728fde6ae006 laundry-3-partial-seed4032.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 37e60085f91c926675d910d2ed5bcf5bc9549625ac036a0248882df1b06b85af laundry-3-partial-seed4033.jsonl (episode): grasp +30, observe +62, set apart 1 grasp / 0 observation
  - log sha256 d701a1be017443b2902780a26da74c1af2541b1e65298fec308e69eb341d8c5f laundry-3-partial-seed4034.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 911c223ebda71b331e53eb50f3f449d031e027c24d15490860861139d1bf97b7 laundry-3-partial-seed4035.jsonl (episode): grasp +19, observe +40, set apart 1 grasp / 0 observation
  - log sha256 a67554ca1ce5df232b00a665e994f58676d241688e333682bf4629aacd27099a laundry-3-partial-seed4036.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 7215f77a8bf378d80d446c66192e5fa644997e50ba84fdb1db8111b953e3055d laundry-3-partial-seed4037.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 0ab0b775bda7d0360ab48fdaadf7e5d90e6cff3ced4b95226a191982dd926cc6 laundry-3-partial-seed4038.jsonl (episode): grasp +14, observe +32, set apart 2 grasp / 0 observation
  - log sha256 dae1b0ab2911345bb8505c22c80a9043bb467b27d3909f63e8135030fa1deba4 laundry-3-partial-seed4039.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 a04c377652bf8473f7be9a8b1da22a83e9597f40568e1d32a6f60a8110a10691 laundry-3-partial-seed4040.jsonl (episode): grasp +30, observe +62, set apart 1 grasp / 0 observation
  - log sha256 25f8477ebcb1fb5c9c67b020edf35375bee1b80d59e7e00656a90040e87f895a laundry-3-partial-seed4041.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 1279688b3b32ba4e748d700d36706ba3a73d42b648f5b8a0695f38289f78d1ab laundry-3-partial-seed4042.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 04fc25714440ff65f156fab08b4ce6fd525f04712e8aa41524186837352317aa laundry-3-partial-seed4043.jsonl (episode): grasp +39, observe +82, set apart 2 grasp / 0 observation
  - log sha256 2a93749909727a8229470be19ccdf71b1a78991aa18586607c2b6e4d01fbc629 laundry-3-partial-seed4044.jsonl (episode): grasp +15, observe +32, set apart 1 grasp / 0 observation
  - log sha256 f2fa250caa87fefce8373dbbf1ebdc92a26276ed099ce609afc0be7606f721ac laundry-3-partial-seed4045.jsonl (episode): grasp +22, observe +46, set apart 1 grasp / 0 observation
  - log sha256 407b557090e399f884fa0057fce4a41dc7f6b4c23aaea94d372212cb76ed1460 laundry-3-partial-seed4046.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 1f039beaf519263f79a41a7a873ebf841a8863a34ceb181e57321aae8d6e270e laundry-3-partial-seed4047.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 7633f06a943ca1caec9f0f4cf6737f1f7cc912b7365e1f545710d6fe00ba184c laundry-3-partial-seed4048.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 4d338df59a06d75157ae46e08c35999909cc79017cc30d94b9fe6cf814b91946 laundry-3-partial-seed4049.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 fc81e69561bb049ea21bb0de65345580745a1d3428bf2b4bd6539d94002be7d7 laundry-3-partial-seed4050.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 3e6614eca8d0ccfb316216bbe9483f02e2ad7edb7014c2736a54f4e4e8a2ed1d laundry-3-partial-seed4051.jsonl (episode): grasp +30, observe +62, set apart 1 grasp / 0 observation
  - log sha256 8c80c88335106f17579aa7f0e18cb639d854151c310d6d5795d724e1ffe0a9bb laundry-3-partial-seed4052.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 121ee22f1f09e670a0febbb0358a7718a2f09f5811d8c5535f32457022da0856 laundry-3-partial-seed4053.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 5abeb49aa7f319a1115b2a8864a8f864613a01bb19abe9f6080c37d833afeb4f laundry-3-partial-seed4054.jsonl (episode): grasp +4, observe +8, set apart 0 grasp / 0 observation
  - log sha256 6078f29a38c39e4d5426cc9d11cf657c0666401b84f18654ccfadf583cdf96f7 laundry-3-partial-seed4055.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 2a2cc2afe25a07035c935f12a8c17ac7913996b038daad94596c2f32ef33a525 laundry-3-partial-seed4056.jsonl (episode): grasp +30, observe +64, set apart 3 grasp / 2 observation
  - log sha256 809b7bf25ca2ec5554c751639ea872ff2978ee71a7e7b935fbc068cd0eb0db54 laundry-3-partial-seed4057.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 eb935a0ba79a769f824194d9780c0c8006a88729b2144625f6975e37a81ca1f6 laundry-3-partial-seed4058.jsonl (episode): grasp +34, observe +70, set apart 1 grasp / 0 observation
  - log sha256 5d4100a82b68e86c92d22ba9eba24cf3465fb0866abf228957f619ab09ccedd9 laundry-3-partial-seed4059.jsonl (episode): grasp +31, observe +64, set apart 1 grasp / 0 observation
  - log sha256 e411f7a7054fd2d2512270de80a91cef46367bd59d6e25b6781cf429cfab260e laundry-3-partial-seed4060.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 472c3a49d6ea5b46444524057bbb3fe2314d8e96c9543849fe0004e037a49207 laundry-3-partial-seed4061.jsonl (episode): grasp +39, observe +82, set apart 2 grasp / 0 observation
  - log sha256 66a1c5e4b947daa958765470968b31438723a104de40b278c20ecfdf02213263 laundry-3-partial-seed4062.jsonl (episode): grasp +18, observe +38, set apart 1 grasp / 0 observation
  - log sha256 99550dd970a76bb689097b7f0a1f5e4f0b91ea77286962ac1fb9563957302a17 laundry-3-partial-seed4063.jsonl (episode): grasp +18, observe +38, set apart 1 grasp / 0 observation
  - log sha256 99c03da5a3cbc6a1f6f1af31e506f8b9cf012f173c70f03d1dceb3bd58b637be laundry-3-partial-seed4064.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 d73e13a99f54c0855e79bd4f5bf44621b7aa8b84a924f4afbe36932fe697d8ac laundry-3-partial-seed4065.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 bba7d7fcd1c6f9ac976f906cf0f0f0eaf68d0f8f99674ffbc5847d3920f24bf3 laundry-3-partial-seed4066.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 841bd45d181d8d88db16f3dc5bfcd660c379f69645e169f71be623e8d69f274b laundry-3-partial-seed4067.jsonl (episode): grasp +19, observe +40, set apart 1 grasp / 0 observation
  - log sha256 910ebd9f9a9968978fa9badbdab46060667a35fe14a3d85203d546c1452c0264 laundry-3-partial-seed4068.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 2c2c21a2c4f3500ebe6729bbb27f2ce8b5149947004780eeadb415e065c9d444 laundry-3-partial-seed4069.jsonl (episode): grasp +13, observe +28, set apart 1 grasp / 0 observation
  - log sha256 c4762cc888cd18936da54729f61bad406f7492741d9353d39b5cd19e9eeef1bd laundry-3-partial-seed4070.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 5b41a2fdb2e5b06d59788a23d4764e75eea8c5f8eebf856c46082e9e26c6b2af laundry-3-partial-seed4071.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 aef1e5ec2f349b4eef92f4857aeb617d47e8354423cea61a50ac64ba4169a34c laundry-3-partial-seed4072.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 7aa8992e6520e4871a370f1ebb05ca10a5b2c4ca1d139b0c0bac7dc0ce3cc55a laundry-3-partial-seed4073.jsonl (episode): grasp +21, observe +44, set apart 1 grasp / 0 observation
  - log sha256 45e29fe661784950061d0a715ec1eeda8a8f629fd6ceae95fa6714e9625ff162 laundry-3-partial-seed4074.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 ff0c6daa317e4c14dda9a1ec8f6aa923cd8b4237ef41e1baa6f8d700d1efc429 laundry-3-partial-seed4075.jsonl (episode): grasp +30, observe +62, set apart 1 grasp / 0 observation
  - log sha256 382063ff334a03d35cafede2b904a8641cca95e524cda535e47ff09d8cd62786 laundry-3-partial-seed4076.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 34b59e92b355360b95c48b95f50a6755f7984e5752395587558bf9c45a1f9175 laundry-3-partial-seed4077.jsonl (episode): grasp +17, observe +36, set apart 1 grasp / 0 observation
  - log sha256 a75df1e13a89b8c85f3ea06a747d06ab68b6636d1ac5192e4c4e1d9f3a49e153 laundry-3-partial-seed4078.jsonl (episode): grasp +15, observe +32, set apart 1 grasp / 0 observation
  - log sha256 437bf7d6ae358b7d1d1aaef5fb41efbf132b23242301015b2b5d3190e548ed34 laundry-3-partial-seed4079.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 b4e9143c4f30bff0e6c77b351ada64704bc6558e5db55df22998a21eef414d5a laundry-3-partial-seed4080.jsonl (episode): grasp +24, observe +52, set apart 2 grasp / 0 observation
  - log sha256 5e3e39f080d06436b2a71f85e5ed7dd350201d14320cf8bf69b144c2b4e88fc4 laundry-3-partial-seed4081.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 53d92455ba592633384cf056be10381872ba703f75a6debe345d69507c6a34ec laundry-3-partial-seed4082.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 86dd418b5bb7f491116f6b576a651cfaae96800b8fc66c56cb50ce9adc503851 laundry-3-partial-seed4083.jsonl (episode): grasp +16, observe +34, set apart 1 grasp / 0 observation
  - log sha256 5926aa1527497bbea49ef87fededc41e093edb95947bd4ea04afe3cd5f5caa13 laundry-3-partial-seed4084.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 654e0537b9c8ceddb26d4e91bea3a6528f9ae7b60de14d880787e944a87c7dc6 laundry-3-partial-seed4085.jsonl (episode): grasp +17, observe +36, set apart 1 grasp / 0 observation
  - log sha256 5a8927dce0265b26dba3593408998a92800c1536f54441db50a5b4c51ea22293 laundry-3-partial-seed4086.jsonl (episode): grasp +38, observe +80, set apart 3 grasp / 2 observation
  - log sha256 632f77157e3177d7f40dc1943e2f23c9e4ad41f7aa3593b5776a0c13768a3722 laundry-3-partial-seed4087.jsonl (episode): grasp +5, observe +14, set apart 3 grasp / 2 observation
  - log sha256 7654cbcdd9cdda8080b9e98c166e2ccf8ed427477c90ea627e2baa904362584d laundry-3-partial-seed4088.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 1f6a2481cbc2526da0b3acc2baa0cac251044507522790794365af8ecfe2cc6b laundry-3-partial-seed4089.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 54304c345e80781bd23cdcee00e5e2d060b3e98bb4afc316cc179ca1df720edc laundry-3-partial-seed4090.jsonl (episode): grasp +28, observe +58, set apart 1 grasp / 0 observation
  - log sha256 6e09a02df817cbd8eb55c7a0a8e2c7de1604ec0b79e50fa36689275cdcf44f1f laundry-3-partial-seed4091.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 4de061c124bfb08b308f2ee87e429f6eb2f41e8ed23052245fa5e33c7fcf331d laundry-3-partial-seed4092.jsonl (episode): grasp +13, observe +28, set apart 1 grasp / 0 observation
  - log sha256 8db9782209ed18813ef1a4097111a6f49be19ae6bf37614130b22f6c4203dfbb laundry-3-partial-seed4093.jsonl (episode): grasp +17, observe +36, set apart 1 grasp / 0 observation
  - log sha256 fe1336d78dc8412b41a4b7e0376141b5b90244b6ce90864cff37dca5906b1267 laundry-3-partial-seed4094.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 cc7b77969d164782414cd82ffa866a425760fcfe0d2ab6b73a49956b8b4cd8ab laundry-3-partial-seed4095.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 82e6a058a70cb1e75eaf9a3cd7f0ed0ad80825ed642dd6c5ad79353ae05660ad laundry-3-partial-seed4096.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 e9d62e08e0b099e9872c1a5dae5a79f9cf1127ac266886ae2fbca15e9129701b laundry-3-partial-seed4097.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 9dc8fd194b1932b4dc47bcdefdd3973b4fc32baeb49a9f1f6f28a5d410e5a6fc laundry-3-partial-seed4098.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 421f0a027ecaaefdf574d598e22ac41165f6bf99cf79a172085cab6605e69f54 laundry-3-partial-seed4099.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 b61c8879f1882ec3202a2dc4f1de39438c83ec3611059bc1970c3eaf9e5bf878 laundry-3-partial-seed4100.jsonl (episode): grasp +17, observe +36, set apart 1 grasp / 0 observation
  - added grasp[move L->R highest shallow/config-1]: [[0, 0, 0, 0, 0], [18, 7, 0, 0, 0], [7, 1, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0]]
  - added grasp[move L->R wrinkle deep/config-1]: [[0, 0, 0, 0, 0], [0, 4, 0, 0, 0], [0, 4, 59, 0, 0], [0, 5, 35, 114, 0], [0, 0, 0, 0, 0]]
  - added grasp[move L->R wrinkle shallow/config-1]: [[1, 0, 0, 0, 0], [5, 10, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0]]
  - added grasp[move L->R wrinkle shallow/config-3]: [[0, 0, 0, 0, 0], [63, 87, 0, 0, 0], [166, 55, 150, 0, 0], [23, 15, 8, 13, 0], [0, 0, 0, 0, 0]]
  - added grasp[move R->L highest shallow/config-1]: [[0, 0, 0, 0, 0], [41, 37, 0, 0, 0], [6, 0, 1, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0]]
  - added grasp[move R->L wrinkle deep/config-1]: [[0, 0, 0, 0, 0], [0, 3, 0, 0, 0], [0, 2, 47, 0, 0], [1, 5, 56, 132, 0], [0, 0, 0, 0, 0]]
  - added grasp[move R->L wrinkle shallow/config-1]: [[0, 0, 0, 0, 0], [2, 15, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0]]
  - added grasp[move R->L wrinkle shallow/config-3]: [[0, 0, 0, 0, 0], [75, 91, 0, 0, 0], [188, 41, 164, 0, 0], [35, 11, 16, 16, 0], [0, 0, 0, 0, 0]]
  - added grasp[remove L]: [[0, 0, 0, 0, 0], [1, 126, 0, 0, 0], [0, 0, 2, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0]]
  - added grasp[remove R]: [[0, 0, 0, 0, 0], [1, 119, 0, 0, 0], [0, 1, 1, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0]]
  - added observe[left]: [[994, 2, 0, 0, 0], [0, 384, 40, 3, 0], [0, 101, 392, 58, 3], [0, 8, 51, 127, 29], [0, 0, 0, 0, 0]]
  - added observe[right]: [[937, 0, 0, 0, 0], [0, 373, 81, 2, 0], [0, 88, 369, 57, 6], [0, 6, 54, 197, 22], [0, 0, 0, 0, 0]]
discount: 0.95
rewards:
  remove_several: -100.0
  remove_one: 1.0
  remove_last: 5.0
  otherwise: -1.0
initial_belief:
  left: [1.0, 0.0, 0.0, 0.0, 0.0]
  right: [0.0, 0.25, 0.25, 0.25, 0.25]
more_than_three:
  4: 0.5
  5: 0.5
actions: paper
smoothing:
  alpha: 1.0
grasp:
  move R->L highest deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 119
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 3, 27, 0, 0]
    - [0, 0, 1, 28, 0]
    - [0, 0, 0, 0, 30]
  move R->L highest deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-2'', fresh piles (right) and robot-made
      (left)'
    trials: 119
    table:
    - [0, 0, 0, 0, 0]
    - [0, 31, 0, 0, 0]
    - [0, 5, 23, 0, 0]
    - [0, 0, 2, 28, 0]
    - [0, 0, 0, 0, 30]
  move R->L highest deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-4'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [1, 29, 0, 0, 0]
    - [0, 3, 27, 0, 0]
    - [0, 1, 0, 29, 0]
    - [0, 0, 0, 0, 30]
  move R->L highest shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 205
    table:
    - [0, 0, 0, 0, 0]
    - [61, 47, 0, 0, 0]
    - [28, 4, 6, 0, 0]
    - [19, 2, 8, 0, 0]
    - [19, 1, 10, 0, 0]
    notes: clothsep learn added 85 samples (the provenance lists them)
  move R->L highest shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-3'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [16, 14, 0, 0, 0]
    - [20, 6, 4, 0, 0]
    - [18, 4, 8, 0, 0]
    - [14, 3, 13, 0, 0]
  move R->L wrinkle deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 366
    table:
    - [0, 0, 0, 0, 0]
    - [0, 33, 0, 0, 0]
    - [0, 7, 72, 0, 0]
    - [1, 5, 67, 151, 0]
    - [0, 0, 1, 10, 19]
    notes: clothsep learn added 246 samples (the provenance lists them)
  move R->L wrinkle deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-2'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 4, 26, 0, 0]
    - [0, 0, 6, 24, 0]
    - [0, 0, 1, 3, 26]
  move R->L wrinkle deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-4'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 0, 30, 0, 0]
    - [0, 0, 2, 28, 0]
    - [0, 0, 0, 3, 27]
  move R->L wrinkle shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 137
    table:
    - [0, 0, 0, 0, 0]
    - [18, 29, 0, 0, 0]
    - [10, 10, 10, 0, 0]
    - [19, 6, 4, 1, 0]
    - [19, 5, 3, 2, 1]
    notes: clothsep learn added 17 samples (the provenance lists them)
  move R->L wrinkle shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-3'', fresh piles (right) and robot-made
      (left)'
    trials: 757
    table:
    - [0, 0, 0, 0, 0]
    - [84, 112, 0, 0, 0]
    - [198, 54, 171, 0, 0]
    - [46, 16, 28, 18, 0]
    - [14, 3, 7, 4, 2]
    notes: clothsep learn added 637 samples (the provenance lists them)
  move L->R highest deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 119
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 3, 27, 0, 0]
    - [0, 0, 1, 28, 0]
    - [0, 0, 0, 0, 30]
  move L->R highest deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-2'', fresh piles (right) and robot-made
      (left)'
    trials: 119
    table:
    - [0, 0, 0, 0, 0]
    - [0, 31, 0, 0, 0]
    - [0, 5, 23, 0, 0]
    - [0, 0, 2, 28, 0]
    - [0, 0, 0, 0, 30]
  move L->R highest deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-4'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [1, 29, 0, 0, 0]
    - [0, 3, 27, 0, 0]
    - [0, 1, 0, 29, 0]
    - [0, 0, 0, 0, 30]
  move L->R highest shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 153
    table:
    - [0, 0, 0, 0, 0]
    - [38, 17, 0, 0, 0]
    - [29, 5, 5, 0, 0]
    - [19, 2, 8, 0, 0]
    - [19, 1, 10, 0, 0]
    notes: clothsep learn added 33 samples (the provenance lists them)
  move L->R highest shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-3'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [16, 14, 0, 0, 0]
    - [20, 6, 4, 0, 0]
    - [18, 4, 8, 0, 0]
    - [14, 3, 13, 0, 0]
  move L->R wrinkle deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 341
    table:
    - [0, 0, 0, 0, 0]
    - [0, 34, 0, 0, 0]
    - [0, 9, 84, 0, 0]
    - [0, 5, 46, 133, 0]
    - [0, 0, 1, 10, 19]
    notes: clothsep learn added 221 samples (the provenance lists them)
  move L->R wrinkle deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-2'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 4, 26, 0, 0]
    - [0, 0, 6, 24, 0]
    - [0, 0, 1, 3, 26]
  move L->R wrinkle deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-4'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 0, 30, 0, 0]
    - [0, 0, 2, 28, 0]
    - [0, 0, 0, 3, 27]
  move L->R wrinkle shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 136
    table:
    - [1, 0, 0, 0, 0]
    - [21, 24, 0, 0, 0]
    - [10, 10, 10, 0, 0]
    - [19, 6, 4, 1, 0]
    - [19, 5, 3, 2, 1]
    notes: clothsep learn added 16 samples (the provenance lists them)
  move L->R wrinkle shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-3'', fresh piles (right) and robot-made
      (left)'
    trials: 700
    table:
    - [0, 0, 0, 0, 0]
    - [72, 108, 0, 0, 0]
    - [176, 68, 157, 0, 0]
    - [34, 20, 20, 15, 0]
    - [14, 3, 7, 4, 2]
    notes: clothsep learn added 580 samples (the provenance lists them)
  remove L:
    units: counts
    source: 'twin calibration: grasp kind ''remove'', fresh piles (right) and robot-made (left)'
    trials: 248
    table:
    - [0, 0, 0, 0, 0]
    - [1, 156, 0, 0, 0]
    - [0, 19, 12, 0, 0]
    - [0, 5, 25, 0, 0]
    - [0, 5, 24, 0, 1]
    notes: clothsep learn added 129 samples (the provenance lists them)
  remove R:
    units: counts
    source: 'twin calibration: grasp kind ''remove'', fresh piles (right) and robot-made (left)'
    trials: 241
    table:
    - [0, 0, 0, 0, 0]
    - [1, 149, 0, 0, 0]
    - [0, 20, 11, 0, 0]
    - [0, 5, 25, 0, 0]
    - [0, 5, 24, 0, 1]
    notes: clothsep learn added 122 samples (the provenance lists them)
observe:
  left:
    units: counts
    source: 'twin calibration: one sample per area and trial (garments there against seen there)'
    trials: 4826
    table:
    - [2309, 3, 0, 0, 0]
    - [0, 716, 40, 3, 0]
    - [0, 263, 556, 60, 3]
    - [0, 85, 164, 262, 32]
    - [0, 45, 79, 75, 131]
    notes: clothsep learn added 2192 samples (the provenance lists them)
  right:
    units: counts
    source: 'twin calibration: one sample per area and trial (garments there against seen there)'
    trials: 4826
    table:
    - [2252, 1, 0, 0, 0]
    - [0, 705, 81, 2, 0]
    - [0, 250, 533, 59, 6]
    - [0, 83, 167, 332, 25]
    - [0, 45, 79, 75, 131]
    notes: clothsep learn added 2192 samples (the provenance lists them)
